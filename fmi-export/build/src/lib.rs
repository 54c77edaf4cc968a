//! fmi-export-build: the build-time half of `fmi-export`.
//!
//! - [`model_description`]: for a model's `build.rs` (as a build-dependency): read and check
//!   its FMI 2.0 model description, the one source of truth of its interface, and generate its
//!   variable table (GUID, model identifier, one `VR_<NAME>` constant per variable, the
//!   `VARIABLES` table over `fmi_export::core::table`, the log categories and an exhaustive
//!   `Var` enum, so that a variable the model does not serve does not compile);
//! - `package` (feature `package`): for the tool that packs the `.fmu` (e.g. an xtask): the
//!   FMI 3.0 description from the FMI 2.0 one, the documentation page, the exported-symbol
//!   check and the archive.
//!
//! It is a crate of its own, not a feature of `fmi-export`, so that an FMU binary never
//! compiles quick-xml or zip: cargo unifies the features of a crate across a workspace build,
//! and the packing tool's `package` would otherwise reach every binary.

#![deny(missing_docs)]

pub mod model_description;
#[cfg(feature = "package")]
pub mod package;
