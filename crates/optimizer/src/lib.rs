//! # semiactive-optimizer
//!
//! - `sqp`: a general smooth constrained optimiser (sequential quadratic programming with a
//!   quasi-Newton Hessian, a merit function and a line search) whose QP subproblems are solved by
//!   Clarabel;
//! - `damping`: the paper's problem, per road and frequency band, and the damping schedule.

pub mod damping;
pub mod sqp;
