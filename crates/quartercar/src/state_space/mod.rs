//! The quarter car as a linear state-space system (`docs/model.md` §2.4): the one set of matrices that the Lyapunov
//! reference variances, the Kalman design ([`crate::observer`]), the time-domain simulation
//! ([`crate::simulation`]) and the exported model ([`state_space`]) are built from.
//!
//! The car state is `x = [zs, zs', zu, zu']` (`m`, `m/s`), with two inputs, the damper force
//! `u` (`N`, positive in extension: `-u` on the body, `+u` on the wheel) and the road
//! displacement `zr` (`m`):
//!
//! ```text
//! x' = A0 x + Bu u + Bz zr
//! A0 = [   0      1     0          0
//!        -k/ms    0     k/ms       0
//!          0      0     0          1
//!         k/mu    0   -(k+kt)/mu   0 ],   Bu = [0, -1/ms, 0, 1/mu],   Bz = [0, 0, 0, kt/mu]
//! ```
//!
//! Each [`crate::Output`] is a row `y = c x + d_u u + d_z zr` ([`CarPlant::output_row`]). The
//! linear damper `u = c1 (zs' - zu') + c2 zs' = K x` with `K = [0, c1 + c2, 0, -c1]` closes the
//! loop: `A = A0 + Bu K`, `C = c + d_u K`, and the road displacement is the only input
//! ([`CarPlant::closed_loop`]). The first-order road `zr' = -a v zr + sqrt(2 a v) sigma w`, `w`
//! white noise of unit intensity, appends `zr` as a fifth state ([`with_road_filter`]).

mod bartels_stewart;
mod delayed;
mod exp_frechet;
mod export;
mod lyapunov;
mod plant;
mod weighted;

pub(crate) use bartels_stewart::LyapunovSolver;
pub(crate) use delayed::{DelayedCovariance, NoiseSource};
pub(crate) use exp_frechet::ExpFrechet;
pub use export::{DenseMatrix, LinearSystem, RoadInput, state_space};
pub use lyapunov::{lyapunov_covariance, lyapunov_variances};
pub use plant::{
    CarPlant, Matrix4, Matrix5, OutputRow, RowVector4, RowVector5, Vector4, Vector5,
    with_road_filter,
};
pub(crate) use weighted::weighted_augmented;
