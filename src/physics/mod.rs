//! The physics: plain Rust, no FFI. Everything here is a pure function of its inputs.

pub mod config;
