//! FMI 2.0 layer; for now only the variable table derived from modelDescription.xml.
//!
//! `modelDescription/modelDescription.xml` is the one source of truth for the FMU interface
//! (DESIGN.md section 6). `build.rs` reads it and generates [`variables`]: the GUID, the model
//! identifier, a `VR_<NAME>` value-reference constant per variable and the
//! [`variables::VARIABLES`] table. The C entry points come in a later issue.

pub mod variables;
