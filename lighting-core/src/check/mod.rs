//! Checking CPU against GPU against f64: the running error bounds
//! (`bound`), the parity check (`parity`) and the input domains it runs on
//! (`domains`), and where a function's error comes from (`attribution`).

pub mod attribution;
pub mod bound;
pub mod domains;
pub mod parity;
