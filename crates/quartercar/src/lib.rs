//! quartercar
