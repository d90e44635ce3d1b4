//! Corrections of Section 2.7: XSPH, Shepard and MLS density re-initialisation, and the
//! Randles–Libersky kernel-gradient correction; and particle shifting and the absorbing
//! zones of wave flumes (not in the paper).

pub mod damping;
pub mod kernel_gradient;
pub mod mls;
pub mod shepard;
pub mod shifting;
pub mod xsph;

use serde::{Deserialize, Serialize};

/// How the density is re-initialised every N steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReinitMethod {
    /// Shepard filter (zeroth order).
    Shepard,
    /// Moving least squares (Dilts 1999), first order; Shepard where `A_i` is singular.
    Mls,
}
