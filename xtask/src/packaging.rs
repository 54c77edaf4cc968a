//! What packing every FMU of this workspace shares beyond the exporter's packaging
//! (`fmi_export_build::package`, re-exported here): where the rotorcraft's description lives,
//! the target directory and where the FMUs go.

use std::path::PathBuf;

pub use fmi_export_build::package::{
    documentation_page, html_escape, read_description, Archive, Description, DocVariable,
    FmiVersion,
};

use crate::Ctx;

/// Where the model description lives in the repository.
pub const MODEL_DESCRIPTION: &str = "modelDescription/modelDescription.xml";

/// The target directory of the workspace.
pub fn target_dir(ctx: &Ctx) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| ctx.root.join("target"))
}

/// `target/fmu`, where the FMUs go.
pub fn fmu_dir(ctx: &Ctx) -> PathBuf {
    target_dir(ctx).join("fmu")
}
