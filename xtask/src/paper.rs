//! `cargo xtask paper`: the virtual-blades study report (issue 5).
//!
//! Packs the FMU, builds the release CLI, makes the Python environment with the package
//! `rotorcraft` (python/, `cargo xtask wheel`) installed, and runs
//! `xtask/paper/study.py`, which writes `target/paper/report.md` and its PNG figures.

use crate::{fmu, run, Ctx};

/// Where the report goes, relative to the workspace root.
pub const REPORT_DIR: &str = "target/paper";

pub fn run_study(ctx: &Ctx) -> Result<(), String> {
    let fmu = fmu::package(ctx)?;
    let cli = crate::release_cli(ctx)?;
    // The study trims and linearizes through the Python package (xtask/paper/cli.py).
    let (python, _) = crate::wheel::install(ctx)?;
    let out = ctx.root.join(REPORT_DIR);
    let (fmu, cli, out) = (
        fmu.display().to_string(),
        cli.display().to_string(),
        out.display().to_string(),
    );
    run(
        ctx,
        &python,
        &[
            "xtask/paper/study.py",
            "--fmu",
            &fmu,
            "--cli",
            &cli,
            "--out",
            &out,
        ],
    )
}
