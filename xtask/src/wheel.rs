//! `cargo xtask wheel`: the Python package `python/` (`import rotorcraft`) built into a wheel
//! in `target/wheels/` by maturin from the project's venv (`target/venv`, pinned in
//! `tests/fmu/requirements.txt`); and the test step of `cargo xtask test`: the wheel installed
//! into a fresh venv and imported there from an empty folder (nothing of the source tree
//! present), then installed into the project venv and its pytest suite `python/tests` run
//! against the release CLI and the packaged FMU.

use std::ffi::OsString;
use std::path::PathBuf;

use crate::{python, run, run_env, Ctx};

/// The pinned numpy of the project venv, for the fresh venv too.
fn pinned(ctx: &Ctx, name: &str) -> Result<String, String> {
    let path = ctx.root.join(python::REQUIREMENTS);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    text.lines()
        .map(str::trim)
        .find(|l| l.to_ascii_lowercase().starts_with(&format!("{name}==")))
        .map(str::to_string)
        .ok_or_else(|| format!("{name} is not pinned in {}", python::REQUIREMENTS))
}

/// Build the wheel with maturin (release, abi3 for CPython 3.11+); returns its path.
pub fn build(ctx: &Ctx) -> Result<PathBuf, String> {
    let python = python::ensure_venv(ctx)?;
    let out = ctx.root.join("target").join("wheels");
    // Only this build's wheel in the folder: the one to install.
    if let Ok(entries) = std::fs::read_dir(&out) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if name.starts_with("rotorcraft-") && name.ends_with(".whl") {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }
    let interpreter = python.to_string_lossy().into_owned();
    let out_str = out.to_string_lossy().into_owned();
    let one: OsString = "1".into();
    run_env(
        ctx,
        &python.clone().into_os_string(),
        &[
            "-m",
            "maturin",
            "build",
            "--release",
            "--manifest-path",
            "python/Cargo.toml",
            "--interpreter",
            &interpreter,
            "--out",
            &out_str,
        ],
        // The module is loaded by Python: it does not link libpython.
        &[("PYO3_BUILD_EXTENSION_MODULE", &one)],
    )?;
    let wheel = std::fs::read_dir(&out)
        .map_err(|e| format!("cannot read {}: {e}", out.display()))?
        .flatten()
        .map(|e| e.path())
        .find(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("rotorcraft-"))
                && p.extension().is_some_and(|x| x == "whl")
        })
        .ok_or_else(|| format!("maturin wrote no rotorcraft wheel into {}", out.display()))?;
    eprintln!("xtask: wrote {}", wheel.display());
    Ok(wheel)
}

/// Build the wheel and install it into the project venv (`cargo xtask paper` trims and
/// linearizes through it); returns the venv's interpreter and the wheel.
pub fn install(ctx: &Ctx) -> Result<(OsString, PathBuf), String> {
    let wheel = build(ctx)?;
    let python = python::ensure_venv(ctx)?.into_os_string();
    let wheel_str = wheel.to_string_lossy().into_owned();
    run(
        ctx,
        &python,
        &[
            "-m",
            "pip",
            "install",
            "--disable-pip-version-check",
            "-q",
            "--force-reinstall",
            "--no-deps",
            &wheel_str,
        ],
    )?;
    Ok((python, wheel))
}

/// `cargo xtask wheel`.
pub fn run_wheel(ctx: &Ctx) -> Result<(), String> {
    build(ctx).map(|_| ())
}

/// What the fresh venv runs, from an empty folder: the package imports from the installed
/// wheel (not from a source tree), carries no FMI entry point, and trims.
const SMOKE: &str = "\
import os, sys, rotorcraft
here = os.path.dirname(rotorcraft.__file__)
assert here.startswith(sys.prefix), (here, sys.prefix)
assert not os.listdir(os.getcwd()), os.listdir(os.getcwd())
import ctypes, glob
lib = ctypes.CDLL(glob.glob(os.path.join(here, '_rotorcraft*.so'))[0])
assert not hasattr(lib, 'fmi2Instantiate'), 'the module exports fmi2 entry points'
t = rotorcraft.trim('bo105', speed_kt=60, blades=4)
assert t.converged and t.residual < 1e-6, t
print('fresh venv:', rotorcraft.__file__, t)
";

/// The test step: build, install into a fresh venv and import there, then the pytest suite.
pub fn test(ctx: &Ctx) -> Result<(), String> {
    let (python, wheel) = install(ctx)?;
    let wheel_str = wheel.to_string_lossy().into_owned();
    let numpy = pinned(ctx, "numpy")?;
    let fresh = ctx.root.join("target").join("wheel-venv");
    let fresh_python = python::make_venv(ctx, &fresh)?.into_os_string();
    let pip = |python: &OsString, extra: &[&str]| {
        let mut args = vec!["-m", "pip", "install", "--disable-pip-version-check", "-q"];
        args.extend_from_slice(extra);
        run(ctx, python, &args)
    };
    pip(&fresh_python, &[&wheel_str, &numpy])?;
    let empty = ctx.root.join("target").join("wheel-empty-dir");
    let _ = std::fs::remove_dir_all(&empty);
    std::fs::create_dir_all(&empty).map_err(|e| format!("cannot make {}: {e}", empty.display()))?;
    eprintln!("$ (in {}) python -c <import check>", empty.display());
    let status = std::process::Command::new(&fresh_python)
        .args(["-I", "-c", SMOKE])
        .current_dir(&empty)
        .status()
        .map_err(|e| format!("cannot start the fresh venv's python: {e}"))?;
    if !status.success() {
        return Err("the wheel does not import in a fresh venv".into());
    }
    let dir = ctx.root.join("target").join("fmu");
    let cli = crate::release_cli(ctx)?;
    let envs = [
        (
            "ROTORCRAFT_FMU",
            &dir.join("Rotorcraft.fmu").into_os_string(),
        ),
        ("ROTORCRAFT_CLI", &cli.into_os_string()),
    ];
    run_env(
        ctx,
        &python,
        &[
            "-m",
            "pytest",
            "python/tests",
            "-q",
            "-p",
            "no:cacheprovider",
        ],
        &envs,
    )
}
