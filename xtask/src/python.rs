//! The Python virtual environment of the FMU tests: `target/venv`, made from the pinned
//! `tests/fmu/requirements.txt` and reused while that file and the Python version are unchanged
//! (a hash of both is kept in `target/venv/.requirements-hash`).
//!
//! Creation tries `python3 -m venv`; where that fails (Debian's python3 without ensurepip) it
//! falls back to `virtualenv`, installed with `pip install --user` if missing. `$PYTHON`
//! overrides the interpreter.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{run, Ctx};

pub const REQUIREMENTS: &str = "tests/fmu/requirements.txt";

/// FNV-1a, 64 bit: enough to notice a changed requirements file.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The base interpreter.
fn base_python() -> String {
    std::env::var("PYTHON").unwrap_or_else(|_| "python3".into())
}

fn python_version(python: &str) -> Result<String, String> {
    let out = Command::new(python)
        .arg("--version")
        .output()
        .map_err(|e| format!("`{python}` could not be started: {e} (set $PYTHON)"))?;
    Ok(String::from_utf8_lossy(&out.stdout).trim().to_string()
        + String::from_utf8_lossy(&out.stderr).trim())
}

/// The venv's interpreter.
pub fn venv_python(venv: &Path) -> PathBuf {
    venv.join("bin").join("python")
}

fn works(python: &Path, args: &[&str]) -> bool {
    Command::new(python)
        .args(args)
        .output()
        .is_ok_and(|o| o.status.success())
}

/// A new venv at `venv` (an old one there is removed first), with pip; returns its interpreter.
/// `python3 -m venv`, else `virtualenv` (installed with `pip install --user` if missing).
pub fn make_venv(ctx: &Ctx, venv: &Path) -> Result<PathBuf, String> {
    let base = base_python();
    let python = venv_python(venv);
    if venv.exists() {
        std::fs::remove_dir_all(venv)
            .map_err(|e| format!("cannot remove the old {}: {e}", venv.display()))?;
    }
    let venv_str = venv.to_string_lossy().into_owned();
    let base_os = base.clone().into();
    let created = run(ctx, &base_os, &["-m", "venv", &venv_str]).is_ok()
        && works(&python, &["-m", "pip", "--version"]);
    if !created {
        eprintln!("xtask: `{base} -m venv` did not give a venv with pip; trying virtualenv");
        let _ = std::fs::remove_dir_all(venv);
        if !works(Path::new(&base), &["-m", "virtualenv", "--version"]) {
            run(
                ctx,
                &base_os,
                &[
                    "-m",
                    "pip",
                    "install",
                    "--user",
                    "--disable-pip-version-check",
                    "virtualenv",
                ],
            )?;
        }
        run(ctx, &base_os, &["-m", "virtualenv", &venv_str])?;
    }
    Ok(python)
}

/// Make sure `target/venv` exists with the pinned requirements; returns its interpreter.
pub fn ensure_venv(ctx: &Ctx) -> Result<PathBuf, String> {
    let venv = ctx.root.join("target").join("venv");
    let requirements = ctx.root.join(REQUIREMENTS);
    let base = base_python();
    let text = std::fs::read(&requirements)
        .map_err(|e| format!("cannot read {}: {e}", requirements.display()))?;
    let stamp = format!("{:016x} {}", fnv1a(&text), python_version(&base)?);
    let stamp_file = venv.join(".requirements-hash");
    let python = venv_python(&venv);
    if std::fs::read_to_string(&stamp_file).ok().as_deref() == Some(stamp.as_str())
        && works(&python, &["-c", "import fmpy, pytest"])
    {
        eprintln!(
            "xtask: reusing {} ({REQUIREMENTS} unchanged)",
            venv.display()
        );
        return Ok(python);
    }
    make_venv(ctx, &venv)?;
    let python_os = python.clone().into_os_string();
    let req = requirements.to_string_lossy().into_owned();
    run(
        ctx,
        &python_os,
        &[
            "-m",
            "pip",
            "install",
            "--disable-pip-version-check",
            "-q",
            "-r",
            &req,
        ],
    )?;
    std::fs::write(&stamp_file, &stamp)
        .map_err(|e| format!("cannot write {}: {e}", stamp_file.display()))?;
    Ok(python)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hash_tells_files_apart() {
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_ne!(fnv1a(b"fmpy==0.3.32\n"), fnv1a(b"fmpy==0.3.31\n"));
    }

    #[test]
    fn every_requirement_is_pinned() {
        let text = std::fs::read_to_string(crate::workspace_root().join(REQUIREMENTS)).unwrap();
        let lines: Vec<&str> = text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
            .collect();
        for name in [
            "fmpy",
            "pytest",
            "numpy",
            "fmu-manipulation-toolbox",
            "libcosimpy",
            "dask",
            "distributed",
            "pyarrow",
            "maturin",
            "control",
            "jsbsim",
        ] {
            assert!(
                lines.iter().any(|l| l
                    .to_ascii_lowercase()
                    .replace('_', "-")
                    .starts_with(&format!("{name}=="))),
                "{name} is not pinned in {REQUIREMENTS}"
            );
        }
        for l in lines {
            assert!(l.contains("=="), "`{l}` is not pinned to one version");
        }
    }
}
