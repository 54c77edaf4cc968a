//! `cargo xtask importers`: the independent importers `tests/fmu/test_importers.py` runs the
//! FMUs in, installed by the project itself and reused once installed (`cargo xtask test`
//! runs this step before the pytest suite):
//!
//! - fmi-sim [`FMI_SIM_VERSION`] (crates.io, the rust-fmi project's FMI 2.0/3.0 simulator):
//!   `cargo install --locked --root target/tools`, so `target/tools/bin/fmi-sim`, kept while it
//!   reports that version;
//! - ecos: ecospy is pinned in `tests/fmu/requirements.txt` (the venv); its library needs
//!   Debian's `libtbb12` (libtbb.so.12), installed with apt-get when it is missing and we are
//!   root, else an error saying what to install.

use std::ffi::OsString;
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

use crate::{run, Ctx};

/// The fmi-sim release the tests are pinned to.
pub const FMI_SIM_VERSION: &str = "0.7.0";

/// The Debian package with the TBB runtime ecos links to, and the library it provides.
const TBB_PACKAGE: &str = "libtbb12";
const TBB_LIBRARY: &str = "libtbb.so.12";

/// Where `cargo install` puts the tools: `target/tools`.
fn tools_root(ctx: &Ctx) -> PathBuf {
    crate::fmu::target_dir(ctx).join("tools")
}

/// `target/tools/bin/fmi-sim`.
pub fn fmi_sim_path(ctx: &Ctx) -> PathBuf {
    tools_root(ctx).join("bin").join("fmi-sim")
}

/// Both importers ready, or a one-line error naming what is missing.
pub fn ensure(ctx: &Ctx) -> Result<(), String> {
    ensure_fmi_sim(ctx)?;
    ensure_tbb(ctx)
}

/// The version line of the installed fmi-sim, if it runs.
fn installed_fmi_sim(ctx: &Ctx) -> Option<String> {
    let out = Command::new(fmi_sim_path(ctx))
        .arg("--version")
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn ensure_fmi_sim(ctx: &Ctx) -> Result<(), String> {
    let wanted = format!("fmi-sim {FMI_SIM_VERSION}");
    if installed_fmi_sim(ctx).as_deref() == Some(wanted.as_str()) {
        eprintln!("xtask: reusing {} ({wanted})", fmi_sim_path(ctx).display());
        return Ok(());
    }
    let root = tools_root(ctx).to_string_lossy().into_owned();
    let krate = format!("fmi-sim@{FMI_SIM_VERSION}");
    let started = Instant::now();
    run(
        ctx,
        &ctx.cargo,
        &["install", "--locked", "--force", "--root", &root, &krate],
    )
    .map_err(|e| format!("fmi-sim could not be installed from crates.io: {e}"))?;
    eprintln!(
        "xtask: fmi-sim {FMI_SIM_VERSION} built and installed in {:.0} s",
        started.elapsed().as_secs_f64()
    );
    match installed_fmi_sim(ctx) {
        Some(v) if v == wanted => Ok(()),
        other => Err(format!(
            "{} reports {other:?} after the install, not \"{wanted}\"",
            fmi_sim_path(ctx).display()
        )),
    }
}

/// True if the dynamic linker knows `libtbb.so.12`.
fn has_tbb() -> bool {
    Command::new("ldconfig")
        .arg("-p")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains(TBB_LIBRARY))
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
}

fn ensure_tbb(ctx: &Ctx) -> Result<(), String> {
    if has_tbb() {
        eprintln!("xtask: {TBB_LIBRARY} present (ecos)");
        return Ok(());
    }
    let missing = format!(
        "ecospy's ecos library needs {TBB_LIBRARY}: install Debian's {TBB_PACKAGE} \
         (apt-get install {TBB_PACKAGE})"
    );
    if !is_root() || Command::new("apt-get").arg("--version").output().is_err() {
        return Err(missing);
    }
    let apt = OsString::from("apt-get");
    let install = ["install", "-y", "--no-install-recommends", TBB_PACKAGE];
    if run(ctx, &apt, &install).is_err() {
        // A fresh machine may have no package lists yet.
        run(ctx, &apt, &["update"]).map_err(|e| format!("{missing}: {e}"))?;
        run(ctx, &apt, &install).map_err(|e| format!("{missing}: {e}"))?;
    }
    if has_tbb() {
        Ok(())
    } else {
        Err(missing)
    }
}
