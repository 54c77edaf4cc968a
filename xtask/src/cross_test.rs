//! `cargo xtask cross-test`: every binary of every packed FMU run on its own platform.
//!
//! Each FMU in `target/fmu` is unzipped to `target/cross/test/<FMU>`; for every platform folder
//! it carries, the C importer `tests/platforms/importer.c` is built for that platform (gcc,
//! mingw-w64, the aarch64 cross gcc) and run there (natively, under Wine, under QEMU user
//! mode) with the FMU's resources in that platform's form: instantiation (and a refused one),
//! the trim, a doublet printed step by step, the FMU state serialized, restored and rerun bit
//! for bit, and the misuse cases. Then:
//!
//! - aarch64's outputs must equal linux64's bit for bit (both use glibc's libm, IEEE 754
//!   arithmetic is exact to the bit, and rustc emits no fused multiply-add unless asked);
//! - win64's outputs may differ by the round-off of the C runtime's math functions (mingw-w64's
//!   libm is not glibc's): each output's largest difference over the run, over its largest
//!   magnitude, must stay below [`win64_bound`], derived in the same run from what a libm that
//!   rounds differently by one ulp (`tests/platforms/ulp_libm.c`) does to the linux64 outputs;
//! - each binary exports exactly the functions of the linux64 binary of the same FMU (whose set
//!   the conformance tests check against the standard's headers).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::cross::Platform;
use crate::packaging::{fmu_dir, read_description, target_dir, Description};
use crate::{robust, Ctx};

/// How many times the effect of a 1-ulp libm difference a win64 output may differ from linux64's
/// (see [`win64_bound`]).
pub const WIN64_ULP_FACTOR: f64 = 100.0;

/// The bound of win64's relative differences for one FMU run: [`WIN64_ULP_FACTOR`] times the
/// largest relative difference the 1-ulp libm (`tests/platforms/ulp_libm.c`, preloaded into the
/// linux64 run) makes in any output of the same run, plus 4 ulps of relative round-off. It is
/// measured in the same run, so it follows the model: a model that calls no math function gets
/// a bound of a few ulps, one whose trim amplifies round-off gets a larger one.
pub fn win64_bound(ulp_effect: f64) -> f64 {
    WIN64_ULP_FACTOR * ulp_effect + 4.0 * f64::EPSILON
}

/// The run of one FMU: steps, step size and the importer's options by variable name.
struct Case {
    /// The model identifier of the FMI 2.0 FMU (the FMI 3.0 one adds "3").
    model: &'static str,
    steps: u32,
    h: f64,
    ints: &'static [(&'static str, i32)],
    reals: &'static [(&'static str, f64)],
    input: Option<(&'static str, f64)>,
    outputs: &'static [&'static str],
}

const CASES: &[Case] = &[
    Case {
        model: "Rotorcraft",
        steps: 200,
        h: 0.01,
        ints: &[("N_V", 5)],
        reals: &[],
        input: Some(("d_theta1s", 0.01)),
        outputs: &["u", "w", "p", "q", "r", "theta", "phi", "a_z", "power"],
    },
    Case {
        model: "Turbulence",
        steps: 200,
        h: 0.01,
        ints: &[("seed", 3)],
        reals: &[("V", 30.9), ("h", 100.0)],
        input: Some(("psi", 0.2)),
        outputs: &["wind_N", "wind_E", "wind_D", "u_g", "v_g", "w_g"],
    },
    Case {
        model: "Autopilot",
        steps: 200,
        h: 0.01,
        ints: &[],
        reals: &[],
        input: Some(("q", 0.05)),
        outputs: &["d_theta0", "d_theta1s", "d_theta1c", "d_theta0tr"],
    },
];

/// One platform's run of one FMU: the printed rows, and the binary's exported functions.
struct Run {
    rows: Vec<Vec<f64>>,
    last_line: String,
    exports: BTreeSet<String>,
}

/// `cargo xtask cross-test`.
pub fn run(ctx: &Ctx) -> Result<(), String> {
    let work = target_dir(ctx).join("cross").join("test");
    let mut importers: Vec<(Platform, PathBuf)> = Vec::new();
    let mut tested = 0;
    for case in CASES {
        for version in [2, 3] {
            let name = match version {
                2 => case.model.to_string(),
                _ => format!("{}3", case.model),
            };
            let fmu = fmu_dir(ctx).join(format!("{name}.fmu"));
            let dir = work.join(&name);
            robust::unzip(&fmu, &dir)?;
            let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
                .map_err(|e| format!("{name}: {e}"))?;
            let description = read_description(&xml).map_err(|e| format!("{name}: {e}"))?;
            let mut reference: Option<(Run, f64)> = None;
            for platform in Platform::ALL {
                let Some(binary) = binary_of(&dir, platform, version, &description) else {
                    continue;
                };
                let importer = match importers.iter().find(|(p, _)| *p == platform) {
                    Some((_, path)) => path.clone(),
                    None => {
                        let path = build_importer(ctx, platform, &work)?;
                        importers.push((platform, path.clone()));
                        path
                    }
                };
                let args = importer_args(case, version, platform, &dir, &binary, &description)?;
                let run = run_importer(platform, &importer, &args, &binary, version, None)
                    .map_err(|e| format!("{name} on {}: {e}", platform.name()))?;
                eprintln!("xtask: {name} on {}: {}", platform.name(), run.last_line);
                match &reference {
                    None if platform == Platform::Linux64 => {
                        let shim = ulp_libm(ctx, &work)?;
                        let other_libm =
                            run_importer(platform, &importer, &args, &binary, version, Some(&shim))
                                .map_err(|e| format!("{name} with a 1-ulp libm: {e}"))?;
                        let effect = relative_differences(&run.rows, &other_libm.rows)
                            .into_iter()
                            .fold(0.0_f64, f64::max);
                        eprintln!(
                            "xtask: {name}: a libm 1 ulp off moves the outputs by {effect:.2e} \
                             (relative); win64 bound {:.2e}",
                            win64_bound(effect)
                        );
                        reference = Some((run, effect));
                    }
                    None => return Err(format!("{name}: no linux64 binary to compare with")),
                    Some((linux, effect)) => {
                        compare(&name, platform, linux, &run, case.outputs, *effect)?;
                    }
                }
                tested += 1;
            }
        }
    }
    eprintln!("xtask: cross-test: {tested} binaries run on their platforms");
    Ok(())
}

/// The FMU's binary for `platform`, if it carries one.
fn binary_of(dir: &Path, platform: Platform, version: u32, d: &Description) -> Option<PathBuf> {
    let folder = match version {
        2 => platform.fmi2_folder()?,
        _ => platform.fmi3_folder(),
    };
    let path = dir
        .join("binaries")
        .join(folder)
        .join(platform.fmu_library(&d.model_identifier));
    path.exists().then_some(path)
}

/// The importer built for `platform`.
fn build_importer(ctx: &Ctx, platform: Platform, work: &Path) -> Result<PathBuf, String> {
    let source = ctx.root.join("tests").join("platforms").join("importer.c");
    let exe = work.join(match platform {
        Platform::Win64 => "importer-win64.exe".to_string(),
        p => format!("importer-{}", p.name()),
    });
    let mut command = Command::new(platform.c_compiler());
    command
        .args(["-O2", "-std=c11", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(&exe)
        .arg(&source);
    if platform != Platform::Win64 {
        command.args(["-ldl", "-lm"]);
    }
    let out = command.output().map_err(|e| {
        format!(
            "platform {}: {} could not be started ({e}): install Debian's {}",
            platform.name(),
            platform.c_compiler(),
            platform.debian_packages().join(" ")
        )
    })?;
    if !out.status.success() {
        return Err(format!(
            "platform {}: building the importer failed: {}",
            platform.name(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(exe)
}

/// The value reference of variable `name`.
fn vr(d: &Description, name: &str) -> Result<String, String> {
    d.variables
        .iter()
        .find(|v| v.name == name)
        .map(|v| v.value_reference.clone())
        .ok_or_else(|| format!("{}: no variable {name}", d.model_identifier))
}

fn importer_args(
    case: &Case,
    version: u32,
    platform: Platform,
    dir: &Path,
    binary: &Path,
    d: &Description,
) -> Result<Vec<String>, String> {
    let resources = dir.join("resources");
    let resources = match version {
        2 => platform.resources_uri(&resources),
        _ => platform.resources_path(&resources),
    };
    let mut args = vec![
        format!("fmi{version}"),
        platform.native_path(binary),
        resources,
        d.guid.clone(),
        case.steps.to_string(),
        case.h.to_string(),
    ];
    for (name, value) in case.ints {
        args.push(format!("int={}:{value}", vr(d, name)?));
    }
    for (name, value) in case.reals {
        args.push(format!("real={}:{value}", vr(d, name)?));
    }
    if let Some((name, amplitude)) = case.input {
        args.push(format!("input={}:{amplitude}", vr(d, name)?));
    }
    let outs: Result<Vec<String>, String> = case.outputs.iter().map(|n| vr(d, n)).collect();
    args.push(format!("out={}", outs?.join(",")));
    Ok(args)
}

/// `tests/platforms/ulp_libm.c` built for linux64 (once per run).
fn ulp_libm(ctx: &Ctx, work: &Path) -> Result<PathBuf, String> {
    let shim = work.join("ulp_libm.so");
    if shim.exists() {
        return Ok(shim);
    }
    let source = ctx.root.join("tests").join("platforms").join("ulp_libm.c");
    let out = Command::new("gcc")
        .args([
            "-O2",
            "-fno-builtin",
            "-shared",
            "-fPIC",
            "-Wall",
            "-Werror",
            "-o",
        ])
        .arg(&shim)
        .arg(&source)
        .args(["-ldl", "-lm"])
        .output()
        .map_err(|e| format!("gcc could not be started: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "building {}: {}",
            source.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(shim)
}

/// Runs the importer on `platform`; `preload`: a library preloaded into a linux64 run.
fn run_importer(
    platform: Platform,
    importer: &Path,
    args: &[String],
    binary: &Path,
    version: u32,
    preload: Option<&Path>,
) -> Result<Run, String> {
    let runner = platform.runner();
    let mut command = match runner.split_first() {
        Some((program, rest)) => {
            let mut c = Command::new(program);
            c.args(rest).arg(importer);
            c
        }
        None => Command::new(importer),
    };
    // Wine: a prefix of our own, quiet, no desktop integration.
    if platform == Platform::Win64 {
        let prefix = importer.with_file_name("wineprefix");
        command
            .env("WINEPREFIX", prefix)
            .env("WINEDEBUG", "-all")
            .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
    }
    if let Some(library) = preload {
        command.env("LD_PRELOAD", library);
    }
    let out = command.args(args).output().map_err(|e| {
        format!(
            "{} could not be started ({e}): install Debian's {}",
            runner.first().copied().unwrap_or("the importer"),
            platform.debian_packages().join(" ")
        )
    })?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        return Err(format!(
            "the importer failed ({}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    let last_line = stdout.lines().last().unwrap_or_default().to_string();
    if !last_line.starts_with("importer: ok") {
        return Err(format!("the importer did not finish: {last_line}"));
    }
    let rows = stdout
        .lines()
        .filter(|l| !l.starts_with("importer:"))
        .map(|l| {
            // "k bits bits ...": the step number, then each output's IEEE 754 bits in hex.
            l.split_whitespace()
                .enumerate()
                .map(|(i, x)| match i {
                    0 => x.parse::<f64>().map_err(|e| format!("{x}: {e}")),
                    _ => u64::from_str_radix(x, 16)
                        .map(f64::from_bits)
                        .map_err(|e| format!("{x}: {e}")),
                })
                .collect::<Result<Vec<f64>, String>>()
        })
        .collect::<Result<Vec<_>, String>>()?;
    Ok(Run {
        rows,
        last_line,
        exports: exports(platform, binary, version)?,
    })
}

/// The functions the binary exports (ELF: `nm -D --defined-only`; PE: the export table of
/// `objdump -p`).
fn exports(platform: Platform, binary: &Path, version: u32) -> Result<BTreeSet<String>, String> {
    let (tool, args): (&str, &[&str]) = match platform {
        Platform::Linux64 => ("nm", &["-D", "--defined-only"]),
        Platform::Aarch64 => ("aarch64-linux-gnu-nm", &["-D", "--defined-only"]),
        Platform::Win64 => ("x86_64-w64-mingw32-objdump", &["-p"]),
    };
    let out = Command::new(tool)
        .args(args)
        .arg(binary)
        .output()
        .map_err(|e| format!("{tool} could not be started: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let names: BTreeSet<String> = match platform {
        Platform::Win64 => text
            .lines()
            .skip_while(|l| !l.contains("[Ordinal/Name Pointer] Table"))
            .skip(1)
            .take_while(|l| l.trim_start().starts_with('['))
            .filter_map(|l| l.split(']').nth(1))
            .map(|s| s.trim().to_string())
            .collect(),
        _ => text
            .lines()
            .filter_map(|l| l.split_whitespace().last())
            .map(str::to_string)
            .collect(),
    };
    let prefix = format!("fmi{version}");
    if names.is_empty() || names.iter().any(|n| !n.starts_with(&prefix)) {
        return Err(format!(
            "{} must export only {prefix} functions, exports {names:?}",
            binary.display()
        ));
    }
    Ok(names)
}

fn compare(
    name: &str,
    platform: Platform,
    linux: &Run,
    run: &Run,
    outputs: &[&str],
    ulp_effect: f64,
) -> Result<(), String> {
    if run.exports != linux.exports {
        let missing: Vec<_> = linux.exports.difference(&run.exports).collect();
        let extra: Vec<_> = run.exports.difference(&linux.exports).collect();
        return Err(format!(
            "{name} on {}: exports differ from linux64's: missing {missing:?}, extra {extra:?}",
            platform.name()
        ));
    }
    if run.rows.len() != linux.rows.len() {
        return Err(format!(
            "{name} on {}: {} rows against linux64's {}",
            platform.name(),
            run.rows.len(),
            linux.rows.len()
        ));
    }
    match platform {
        Platform::Aarch64 | Platform::Linux64 => {
            for (k, (a, b)) in linux.rows.iter().zip(&run.rows).enumerate() {
                if a.iter()
                    .map(|x| x.to_bits())
                    .ne(b.iter().map(|x| x.to_bits()))
                {
                    return Err(format!(
                        "{name} on {}: row {k} differs from linux64's bit for bit: {a:?} against {b:?}",
                        platform.name()
                    ));
                }
            }
            eprintln!(
                "xtask: {name} on {}: bit for bit linux64's",
                platform.name()
            );
        }
        Platform::Win64 => {
            let worst = relative_differences(&linux.rows, &run.rows);
            let (column, largest) = worst
                .iter()
                .copied()
                .enumerate()
                .fold((0, 0.0_f64), |a, (i, d)| if d > a.1 { (i, d) } else { a });
            let label = outputs.get(column).copied().unwrap_or("?");
            let bound = win64_bound(ulp_effect);
            eprintln!(
                "xtask: {name} on win64: largest relative difference from linux64 {largest:.2e} \
                 ({label}), bound {bound:.2e}"
            );
            if largest.is_nan() || largest > bound {
                return Err(format!(
                    "{name} on win64: {label} differs from linux64's by {largest:.3e} of its \
                     largest magnitude, more than the bound {bound:.2e}"
                ));
            }
        }
    }
    Ok(())
}

/// Per output column (the time column excluded): the largest |a - b| over the run divided by the
/// largest |a| (or 1 where the output stays 0).
fn relative_differences(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<f64> {
    let columns = a.first().map_or(0, |r| r.len().saturating_sub(1));
    (1..=columns)
        .map(|c| {
            let scale = a.iter().map(|r| r[c].abs()).fold(0.0_f64, f64::max);
            let scale = if scale > 0.0 { scale } else { 1.0 };
            let diff = a
                .iter()
                .zip(b)
                .map(|(x, y)| (x[c] - y[c]).abs())
                .fold(0.0_f64, f64::max);
            diff / scale
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_differences_are_per_output_over_its_largest_magnitude() {
        let a = vec![vec![0.01, 2.0, 0.0], vec![0.02, -4.0, 0.0]];
        let b = vec![vec![0.01, 2.0, 1e-12], vec![0.02, -4.0 + 4e-9, 0.0]];
        let d = relative_differences(&a, &b);
        assert_eq!(d.len(), 2);
        assert!((d[0] - 1e-9).abs() < 1e-15, "{d:?}");
        assert_eq!(d[1], 1e-12);
    }
}
