//! The robustness steps of issue 6 (README "Robustness"):
//!
//! - `unpack`: the packaged FMU unzipped to `target/fmu/unpacked`, where the importer tests
//!   (`tests/fmu_robustness.rs`, run by the workspace tests) load it from.
//! - `valgrind`: memcheck over the C driver `tests/valgrind/driver.c` (built with gcc) that
//!   loads the unpacked binary: 1,000 instantiate/trim/step/free cycles and a 60 s run. Fails on
//!   any invalid access or any definitely or indirectly lost byte. Valgrind is installed from
//!   Debian's packages when missing and running as root; otherwise the step says why it is
//!   skipped.

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::{debian, packaging, run, Ctx};

/// The unpacked FMU.
pub fn unpacked_dir(ctx: &Ctx) -> PathBuf {
    ctx.root.join("target").join("fmu").join("unpacked")
}

/// The unpacked FMI 3.0 FMU.
pub fn unpacked3_dir(ctx: &Ctx) -> PathBuf {
    ctx.root.join("target").join("fmu").join("unpacked3")
}

/// Unzip `target/fmu/Rotorcraft.fmu` and `Rotorcraft3.fmu` (packed by the step before) to
/// `target/fmu/unpacked` and `target/fmu/unpacked3` (removed first: a library a running test
/// has loaded is unlinked, never overwritten).
pub fn unpack(ctx: &Ctx) -> Result<(), String> {
    let dir = ctx.root.join("target").join("fmu");
    unzip(&dir.join("Rotorcraft.fmu"), &unpacked_dir(ctx))?;
    unzip(&dir.join("Rotorcraft3.fmu"), &unpacked3_dir(ctx))
}

pub fn unzip(fmu: &Path, dir: &Path) -> Result<(), String> {
    if dir.exists() {
        std::fs::remove_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let file = std::fs::File::open(fmu)
        .map_err(|e| format!("{}: {e} (run `cargo xtask fmu`)", fmu.display()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    archive
        .extract(dir)
        .map_err(|e| format!("unzipping {}: {e}", fmu.display()))?;
    eprintln!("xtask: unpacked {} to {}", fmu.display(), dir.display());
    Ok(())
}

/// `Ok(true)` if valgrind is there (installed now if need be), `Ok(false)` to skip.
fn ensure_valgrind(ctx: &Ctx) -> Result<bool, String> {
    if debian::succeeds("valgrind", &["--version"]) {
        return Ok(true);
    }
    if !debian::is_root() || !debian::succeeds("apt-get", &["--version"]) {
        eprintln!(
            "xtask: SKIPPED the valgrind memory check: valgrind is not installed and this is \
             not a root shell with apt-get (install it: `apt-get install -y valgrind`)"
        );
        return Ok(false);
    }
    let apt = "apt-get".into();
    let install = ["install", "-y", "--no-install-recommends", "valgrind"];
    if run(ctx, &apt, &install).is_err() {
        run(ctx, &apt, &["update"])?;
        run(ctx, &apt, &install)?;
    }
    Ok(true)
}

/// The figures of a memcheck log: errors, definitely and indirectly lost bytes.
#[derive(Debug, PartialEq)]
struct Summary {
    errors: u64,
    definitely_lost: u64,
    indirectly_lost: u64,
    in_use_at_exit: String,
}

/// The number after `key` in `log`, without thousands separators ("1,234" -> 1234).
fn number_after(log: &str, key: &str) -> Option<u64> {
    let at = log.rfind(key)? + key.len();
    let digits: String = log[at..]
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == ',')
        .filter(|c| *c != ',')
        .collect();
    digits.parse().ok()
}

fn summary(log: &str) -> Result<Summary, String> {
    let errors = number_after(log, "ERROR SUMMARY:").ok_or("no ERROR SUMMARY in the log")?;
    // No leak summary at all means no block was left: "All heap blocks were freed".
    let lost = |kind: &str| number_after(log, kind).unwrap_or(0);
    let in_use_at_exit = log
        .lines()
        .rev()
        .find_map(|l| {
            l.split_once("in use at exit:")
                .map(|(_, r)| r.trim().to_string())
        })
        .unwrap_or_else(|| "0 bytes in 0 blocks".into());
    Ok(Summary {
        errors,
        definitely_lost: lost("definitely lost:"),
        indirectly_lost: lost("indirectly lost:"),
        in_use_at_exit,
    })
}

/// The value reference of `name` in the model description.
fn vr(d: &packaging::Description, name: &str) -> Result<String, String> {
    d.variables
        .iter()
        .find(|v| v.name == name)
        .map(|v| v.value_reference.clone())
        .ok_or_else(|| format!("no variable `{name}` in the model description"))
}

/// Memcheck over the driver: 1,000 cycles, then a 60 s run.
pub fn valgrind(ctx: &Ctx) -> Result<(), String> {
    if !ensure_valgrind(ctx)? {
        return Ok(());
    }
    let dir = unpacked_dir(ctx);
    let so = dir.join("binaries").join("linux64").join("Rotorcraft.so");
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
        .map_err(|e| format!("{}: {e} (the FMU unpack step makes it)", dir.display()))?;
    let d = packaging::read_description(&xml)?;
    let out = ctx.root.join("target").join("valgrind");
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let driver = out.join("driver");
    let source = ctx.root.join("tests").join("valgrind").join("driver.c");
    let s = |p: &Path| p.to_string_lossy().into_owned();
    run(
        ctx,
        &"gcc".into(),
        &[
            "-std=c99",
            "-O1",
            "-g",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-D_POSIX_C_SOURCE=200809L",
            "-o",
            &s(&driver),
            &s(&source),
            "-ldl",
            "-lm",
        ],
    )?;
    // The driver reads the Real outputs first..=last: the run of consecutive value references
    // from the lowest one.
    let mut outputs: Vec<u32> = d
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.kind == "Real")
        .filter_map(|v| v.value_reference.parse().ok())
        .collect();
    outputs.sort_unstable();
    let first = *outputs.first().ok_or("no Real outputs")?;
    let last = outputs
        .iter()
        .zip(first..)
        .take_while(|(vr, expected)| *vr == expected)
        .last()
        .map_or(first, |(vr, _)| *vr);
    let resources = format!("file://{}", dir.join("resources").display());
    let vrs = [
        vr(&d, "N_V")?,
        vr(&d, "step_size_internal")?,
        vr(&d, "d_theta0")?,
        first.to_string(),
        last.to_string(),
    ];
    for (mode, count) in [("cycles", "1000"), ("run", "60")] {
        let log = out.join(format!("{mode}.log"));
        let started = Instant::now();
        let mut args = vec![
            "--tool=memcheck".to_string(),
            "--leak-check=full".into(),
            "--show-leak-kinds=definite,indirect".into(),
            "--errors-for-leak-kinds=definite,indirect".into(),
            "--error-exitcode=99".into(),
            format!("--log-file={}", s(&log)),
            s(&driver),
            s(&so),
            resources.clone(),
            d.guid.clone(),
            mode.into(),
            count.into(),
        ];
        args.extend(vrs.iter().cloned());
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let result = run(ctx, &"valgrind".into(), &args);
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        let figures = summary(&text);
        eprintln!(
            "xtask: valgrind memcheck, {mode} {count}: {} in {:.0} s (log {})",
            match &figures {
                Ok(f) => format!(
                    "{} errors, definitely lost {} bytes, indirectly lost {} bytes, in use at \
                     exit {}",
                    f.errors, f.definitely_lost, f.indirectly_lost, f.in_use_at_exit
                ),
                Err(e) => e.clone(),
            },
            started.elapsed().as_secs_f64(),
            log.display()
        );
        result?;
        let f = figures?;
        if f.errors != 0 || f.definitely_lost != 0 || f.indirectly_lost != 0 {
            return Err(format!("memcheck found problems: see {}", log.display()));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_memcheck_summary_is_read_from_the_log() {
        let log = "==1== HEAP SUMMARY:\n==1==     in use at exit: 1,024 bytes in 3 blocks\n\
                   ==1==    definitely lost: 0 bytes in 0 blocks\n\
                   ==1==    indirectly lost: 2,048 bytes in 1 blocks\n\
                   ==1== ERROR SUMMARY: 1 errors from 1 contexts (suppressed: 0 from 0)\n";
        assert_eq!(
            summary(log).unwrap(),
            Summary {
                errors: 1,
                definitely_lost: 0,
                indirectly_lost: 2048,
                in_use_at_exit: "1,024 bytes in 3 blocks".into(),
            }
        );
        let clean = "==1== All heap blocks were freed -- no leaks are possible\n\
                     ==1== ERROR SUMMARY: 0 errors from 0 contexts\n";
        assert_eq!(summary(clean).unwrap().definitely_lost, 0);
        assert!(summary("garbage").is_err());
    }
}
