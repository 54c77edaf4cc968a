//! `cargo xtask fmu` also packs the exporter's example FMU, `target/fmu/MassSpringDamper.fmu`
//! (FMI 2.0 Co-Simulation), from the binary of `fmi-export/examples/mass-spring-damper` (built
//! by the plain workspace build), through the exporter's packaging alone: what a user of
//! `fmi-export` writes to pack their own model.

use std::path::PathBuf;

use crate::packaging::{
    documentation_page, fmu_dir, read_description, target_dir, Archive, FmiVersion,
};
use crate::Ctx;

/// The example's model description.
pub const DESCRIPTION: &str = "fmi-export/examples/mass-spring-damper/modelDescription.xml";

/// Pack `target/fmu/MassSpringDamper.fmu`; its path.
pub fn package(ctx: &Ctx) -> Result<PathBuf, String> {
    let path = ctx.root.join(DESCRIPTION);
    let xml = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let d = read_description(&xml).map_err(|e| format!("{DESCRIPTION}: {e}"))?;
    let library = target_dir(ctx)
        .join("release")
        .join("libmass_spring_damper.so");
    let intro = "<p>The example FMU of the crate <code>fmi-export</code>: m x'' + c x' + k x = F, \
                 integrated with RK4 in sub-steps of at most 1 ms, the force held over a \
                 communication step.</p>\n";
    Archive::new(&xml, DESCRIPTION, &library, FmiVersion::V2)?
        .documentation(documentation_page(&d, intro))
        .write(&fmu_dir(ctx))
}
