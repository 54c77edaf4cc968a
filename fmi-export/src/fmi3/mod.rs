//! The FMI 3.0 C ABI: the `fmi3*` entry points of `fmi3Functions.h`, which translate pointers,
//! C enums and booleans to the calls of [`crate::core::instance::Instance`], for any model
//! ([`export_fmi3!`](crate::export_fmi3)).
//!
//! Nothing here is compiled into a binary until a crate invokes the macro: the FMI 3.0 binary
//! of a model is a cdylib crate of its own whose source is one `export_fmi3!(Model);`, so that
//! it exports only the fmi3 functions.

pub mod abi;
