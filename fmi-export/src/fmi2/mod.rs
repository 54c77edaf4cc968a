//! The FMI 2.0 C ABI: the `fmi2*` entry points of the common, co-simulation and Model Exchange
//! APIs, which translate pointers and C enums to the calls of
//! [`crate::core::instance::Instance`], for any model ([`export_fmi2!`](crate::export_fmi2)).
//!
//! Nothing here is compiled into a binary until a crate invokes the macro: the FMI 2.0 binary
//! of a model is a cdylib crate whose source is one `export_fmi2!(Model);`.

pub mod abi;
