//! Checking CPU against GPU against f64: the running error bounds
//! (`bound`), the parity check (`parity`) and the input domains it runs on
//! (`domains`), and the buffer layouts of every output path (`layouts`).

pub mod bound;
pub mod domains;
pub mod layouts;
pub mod parity;
