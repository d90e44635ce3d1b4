//! The scheme of a run: its plan ([`plan`], every option resolved once from the case) and
//! the one place that maps the plan to the compiled passes ([`dispatch`]).

pub mod dispatch;
pub mod forms;
pub mod plan;

pub use plan::{EnergyParams, LAG_SAFE_RATIO, Scheme, TransportPlan};
