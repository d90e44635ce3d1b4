//! The neighbour passes that sum the equations of the model over each particle's
//! neighbours, in the order an evaluation runs them: the density and the state that follows
//! from it ([`density`]), the corrections due this step ([`corrections`]), the rates with
//! the forces fused in ([`rates`], or [`mixed`] in `f32` lanes), the forces on their own
//! ([`forces`]), the energy ([`energy`]), the transport velocity's push ([`transport`])
//! and, after the step, particle shifting
//! ([`shifting`], whose fluid sums a mixed plan's rate pass takes); and, outside the step, the fields at arbitrary points
//! ([`interpolation`]) and the free surface along a vertical line ([`surface`]). The walls' terms in these passes live in [`crate::boundary`].
//!
//! Every pass is a gather: particle `i` reads its neighbours and writes only its own
//! entries, so each is a plain rayon `par_iter` with no locks and a result independent of
//! the thread count. The passes are generic over the kernel and the few options that change
//! what a pair computes, so each combination is compiled once and no option is tested per
//! pair; [`crate::scheme::dispatch`] picks the combination.

pub mod corrections;
pub mod density;
pub mod energy;
pub mod forces;
pub mod interpolation;
pub mod mixed;
pub mod rates;
pub mod shifting;
pub mod surface;
pub mod transport;
pub mod wall_strength;
