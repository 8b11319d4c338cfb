//! # semiactive-controller
//!
//! A `no_std`, allocation-free scheduled skyhook controller.
#![cfg_attr(not(any(test, feature = "std")), no_std)]
