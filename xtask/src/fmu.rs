//! `cargo xtask fmu`: build every FMU binary (`cargo build --release --workspace`: the thin
//! cdylib crates `fmus/rotorcraft-fmi2`, `fmi3/`, `fmus/{turbulence,autopilot}-fmi{2,3}`) and
//! pack `target/fmu/Rotorcraft.fmu` and `Rotorcraft3.fmu` (the closed-loop FMUs: see
//! [`crate::control_fmus`]).
//!
//! The archive (deflate, no zip64) holds `modelDescription.xml`, `binaries/linux64/<id>.so`,
//! `resources/aircraft/*.toml`, `resources/aircraft/tables/` (airfoil tables) and
//! `documentation/index.html`, whose variable table is
//! generated here from the model description.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::cross::{CrossBuilds, Platform, DEFAULT_PLATFORMS};
use crate::packaging::{
    documentation_page, fmu_dir, html_escape, read_description, target_dir, Archive, Description,
    FmiVersion, MODEL_DESCRIPTION,
};
use crate::{run, Ctx};

/// `documentation/index.html`: what the FMU is, how to use it from fmpy, the variables.
/// `platforms`: the paragraph on the archive's binaries ([`CrossBuilds::platforms_html`]).
pub fn documentation(
    d: &Description,
    aircraft: &[String],
    interface: &str,
    platforms: &str,
) -> String {
    let aircraft: Vec<String> = aircraft
        .iter()
        .map(|a| format!("<code>{}</code>", html_escape(a)))
        .collect();
    let intro = format!(
        r#"<p>{description}. {interface}, GUID (instantiation token) <code>{guid}</code>.</p>
<p>The model trims itself during initialization (<code>trim</code> = true) at
<code>V_trim</code>, <code>h_trim</code>, <code>gamma_trim</code>, <code>turn_rate_trim</code> and
<code>beta_trim</code>; the inputs <code>d_theta*</code> are increments to the trimmed controls, so a
doublet from trim needs only the doublet. <code>N_V</code> = 0 selects the real blades (periodic
trim); <code>N_V</code> &gt;= N replaces them by N_V virtual blades at fixed azimuths. It is tunable:
a new value takes effect at the next step. Each communication step is integrated with RK4 in
equal sub-steps of at most <code>step_size_internal</code> (default 0: automatic, the largest step
that divides the communication step within 5 deg of azimuth for real blades, within
(lambda_beta + 1) Omega dt &lt;= 0.85 for virtual blades). SI units inside; display units deg,
deg/s, kt and ft.</p>
<p>Built-in aircraft (<code>resources/aircraft</code>): {aircraft}. <code>aircraft</code> may also be
the path of a TOML file in the same format. The Integer <code>aircraft_type</code> selects a
built-in aircraft without a String parameter (1 = bo105, 2 = aw09, 3 = xv15; 0, the default:
<code>aircraft</code> decides). With no start value set the FMU flies the starts of this
description.</p>
<h2>Use from fmpy</h2>
<pre>
import numpy as np
from fmpy import simulate_fmu

# A 1 deg longitudinal cyclic doublet from the 60 kt trim, virtual blades N_V = 10.
t = [0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 10.0]
d = np.radians([0, 0, 1, 1, -1, -1, 0, 0])
doublet = np.array(list(zip(t, d)), dtype=[("time", float), ("d_theta1s", float)])
result = simulate_fmu("Rotorcraft.fmu", stop_time=10.0, output_interval=0.01,
                      start_values={{"aircraft": "bo105", "N_V": 10, "V_trim": 30.87}},
                      input=doublet, output=["q", "theta", "a_z", "trim_converged"])
print(np.degrees(result["q"]).min())
</pre>
"#,
        description = html_escape(&d.description),
        guid = html_escape(&d.guid),
        aircraft = aircraft.join(", "),
        interface = html_escape(interface),
    );
    documentation_page(d, &format!("{intro}{platforms}"))
}

/// The aircraft and N_V whose continuous states the Model Exchange interface declares:
/// `--aircraft NAME` and `--n-v K` of `cargo xtask fmu` (default: the starts of the parameters,
/// bo105 with N_V = 10). The generated descriptions take them as the parameters' starts.
///
/// `--out DIR` writes the two rotorcraft FMUs into DIR instead of `target/fmu` (and not the
/// control FMUs): a non-default build beside the default one the tests use.
///
/// `--platforms LIST` (default [`DEFAULT_PLATFORMS`]: linux64,win64, the FMUs we publish) adds
/// each platform's binaries to every FMU ([`crate::cross`], docs/platforms.md).
#[derive(Debug, Clone, PartialEq)]
pub struct MeTarget {
    pub aircraft: String,
    pub n_v: usize,
    pub out_dir: Option<PathBuf>,
    pub platforms: Vec<Platform>,
}

impl MeTarget {
    /// From the arguments of `cargo xtask fmu`.
    pub fn from_args(args: &[String]) -> Result<MeTarget, String> {
        let mut t = MeTarget {
            aircraft: "bo105".into(),
            n_v: 10,
            out_dir: None,
            platforms: DEFAULT_PLATFORMS.to_vec(),
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let mut value = |flag: &str| {
                it.next()
                    .cloned()
                    .ok_or_else(|| format!("{flag} needs a value"))
            };
            match a.as_str() {
                "--aircraft" => t.aircraft = value("--aircraft")?,
                "--out" => t.out_dir = Some(PathBuf::from(value("--out")?)),
                "--platforms" => t.platforms = Platform::parse_list(&value("--platforms")?)?,
                "--n-v" => {
                    let v = value("--n-v")?;
                    t.n_v = v
                        .parse()
                        .map_err(|_| format!("--n-v must be an integer >= 0, got \"{v}\""))?;
                }
                other => {
                    return Err(format!(
                        "unknown argument `{other}` (cargo xtask fmu [--aircraft NAME] [--n-v K] [--out DIR] [--platforms LIST])"
                    ))
                }
            }
        }
        Ok(t)
    }

    fn label(&self) -> String {
        format!("aircraft {}, N_V = {}", self.aircraft, self.n_v)
    }
}

/// Build both FMUs for the default Model Exchange target: `Rotorcraft.fmu` (FMI 2.0) and
/// `Rotorcraft3.fmu` (FMI 3.0), and the closed-loop FMUs `Turbulence.fmu` and `Autopilot.fmu`
/// ([`crate::control_fmus`]), with the linux64 binaries only (what the study, the closed loop
/// and the benchmarks run here); returns the path of the FMI 2.0 rotorcraft one.
pub fn package(ctx: &Ctx) -> Result<PathBuf, String> {
    let target = MeTarget {
        platforms: vec![Platform::Linux64],
        ..MeTarget::from_args(&[])?
    };
    package_for(ctx, &target)
}

/// Build both FMUs with the Model Exchange states of `target`.
/// With `target.out_dir` only the two rotorcraft FMUs, into that directory.
pub fn package_for(ctx: &Ctx, target: &MeTarget) -> Result<PathBuf, String> {
    build_binaries(ctx)?;
    let cross = crate::cross::build_all(ctx, &target.platforms)?;
    let (xml, layout) = generated_description(ctx, target)?;
    let out_dir = match &target.out_dir {
        Some(dir) => ctx.root.join(dir),
        None => fmu_dir(ctx),
    };
    let fmu2 = package_fmi2(ctx, &xml, &layout, &out_dir, &cross)?;
    package_fmi3(ctx, &xml, &layout, &out_dir, &cross)?;
    if target.out_dir.is_none() {
        crate::control_fmus::package(ctx, &cross)?;
        crate::example_fmu::package(ctx)?;
    }
    Ok(fmu2)
}

/// The plain release build of the workspace: every FMU binary (each a thin cdylib crate that
/// exports exactly its version's functions, checked by [`Archive::new`] when it is packed) and
/// the bins `rotorcraft` and `rotorcraft-fmu-states`.
pub fn build_binaries(ctx: &Ctx) -> Result<(), String> {
    run(ctx, &ctx.cargo, &["build", "--release", "--workspace"])
}

/// The packaged FMI 2.0 description (the source with the Model Exchange states of `target`
/// and its starts) and the state list `resources/model_exchange.json`, from the model itself
/// (the bin `rotorcraft-fmu-states`, built by [`build_binaries`]).
fn generated_description(ctx: &Ctx, target: &MeTarget) -> Result<(String, Vec<u8>), String> {
    let bin = target_dir(ctx)
        .join("release")
        .join("rotorcraft-fmu-states");
    let n_v = target.n_v.to_string();
    let states_of = |json: bool| -> Result<Vec<u8>, String> {
        let mut c = Command::new(&bin);
        c.args([target.aircraft.as_str(), n_v.as_str()]);
        if json {
            c.arg("--json");
        }
        let out = c.output().map_err(|e| format!("{}: {e}", bin.display()))?;
        if !out.status.success() {
            return Err(String::from_utf8_lossy(&out.stderr).trim().to_string());
        }
        Ok(out.stdout)
    };
    let states = crate::model_exchange::parse_states(&String::from_utf8_lossy(&states_of(false)?))?;
    let layout = states_of(true)?;
    let source = read_model_description(ctx)?;
    let with_starts = set_start(&source, "aircraft", &target.aircraft)?;
    let with_starts = set_start(&with_starts, "N_V", &n_v)?;
    let xml = crate::model_exchange::with_model_exchange(&with_starts, &states, &target.label())
        .map_err(|e| format!("{MODEL_DESCRIPTION}: Model Exchange states: {e}"))?;
    Ok((xml, layout))
}

/// `xml` with the start of variable `name` set to `value` (its type element follows the
/// ScalarVariable line).
fn set_start(xml: &str, name: &str, value: &str) -> Result<String, String> {
    let at = xml
        .find(&format!("name=\"{name}\""))
        .ok_or_else(|| format!("no variable `{name}`"))?;
    let start = at
        + xml[at..]
            .find("start=\"")
            .ok_or_else(|| format!("`{name}` has no start"))?
        + "start=\"".len();
    let end = start + xml[start..].find('"').ok_or("unterminated start")?;
    Ok(format!(
        "{}{}{}",
        &xml[..start],
        html_escape(value),
        &xml[end..]
    ))
}

/// Pack `target/fmu/Rotorcraft.fmu` (FMI 2.0 Co-Simulation and Model Exchange) from the binary
/// of `fmus/rotorcraft-fmi2` with the generated description `xml` and the state list `layout`.
pub fn package_fmi2(
    ctx: &Ctx,
    xml: &str,
    layout: &[u8],
    out_dir: &Path,
    cross: &CrossBuilds,
) -> Result<PathBuf, String> {
    let library = target_dir(ctx)
        .join("release")
        .join("librotorcraft_fmi2.so");
    pack(
        ctx,
        xml,
        layout,
        (&library, "rotorcraft_fmi2", cross),
        FmiVersion::V2,
        "FMI 2.0 Co-Simulation and Model Exchange",
        out_dir,
    )
}

/// Pack `target/fmu/Rotorcraft3.fmu` from the binary of `fmi3/` with the FMI 3.0 description
/// generated from the FMI 2.0 one `xml2`.
pub fn package_fmi3(
    ctx: &Ctx,
    xml2: &str,
    layout: &[u8],
    out_dir: &Path,
    cross: &CrossBuilds,
) -> Result<PathBuf, String> {
    let library = target_dir(ctx)
        .join("release")
        .join("librotorcraft_fmi3.so");
    let xml = crate::fmi3_description::to_fmi3(xml2)
        .map_err(|e| format!("{MODEL_DESCRIPTION} to FMI 3.0: {e}"))?;
    pack(
        ctx,
        &xml,
        layout,
        (&library, "rotorcraft_fmi3", cross),
        FmiVersion::V3,
        "FMI 3.0 Co-Simulation and Model Exchange",
        out_dir,
    )
}

fn read_model_description(ctx: &Ctx) -> Result<String, String> {
    let xml_path = ctx.root.join(MODEL_DESCRIPTION);
    std::fs::read_to_string(&xml_path)
        .map_err(|e| format!("cannot read {}: {e}", xml_path.display()))
}

/// Pack `<id>.fmu` (id: the model identifier of `xml`) in `out_dir`: the description, the
/// library as `binaries/<platform>/<id>.so`, the aircraft and the documentation.
fn pack(
    ctx: &Ctx,
    xml: &str,
    layout: &[u8],
    (library, lib, cross): (&Path, &str, &CrossBuilds),
    version: FmiVersion,
    interface: &str,
    out_dir: &Path,
) -> Result<PathBuf, String> {
    let root = &ctx.root;
    let d = read_description(xml).map_err(|e| format!("{MODEL_DESCRIPTION}: {e}"))?;

    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()));
    let archive = Archive::new(xml, MODEL_DESCRIPTION, library, version)?;
    let mut archive = cross
        .add_to(archive, lib, &d.model_identifier, version)?
        .resource("model_exchange.json", layout.to_vec());
    let aircraft_dir = root.join("aircraft");
    let tomls = files_in(&aircraft_dir, |p| {
        p.extension().is_some_and(|x| x == "toml")
    })?;
    if tomls.is_empty() {
        return Err(format!("no aircraft in {}", aircraft_dir.display()));
    }
    let mut names = Vec::new();
    for (p, file) in &tomls {
        names.push(file.trim_end_matches(".toml").to_string());
        archive = archive.resource(&format!("aircraft/{file}"), read(p)?);
    }
    // The airfoil tables the aircraft name (`airfoil_table`), with their sources and licences;
    // the library embeds them too, so an aircraft finds them with or without these files.
    for (p, file) in &files_in(&aircraft_dir.join("tables"), |p| p.is_file())? {
        archive = archive.resource(&format!("aircraft/tables/{file}"), read(p)?);
    }
    archive
        .documentation(documentation(
            &d,
            &names,
            interface,
            &cross.platforms_html(version),
        ))
        .write(out_dir)
}

/// The entries of `dir` that `keep` accepts, sorted: (path, file name).
fn files_in(dir: &Path, keep: impl Fn(&Path) -> bool) -> Result<Vec<(PathBuf, String)>, String> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("cannot list {}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| keep(p))
        .collect();
    paths.sort();
    Ok(paths
        .into_iter()
        .map(|p| {
            let file = p
                .file_name()
                .expect("a file")
                .to_string_lossy()
                .into_owned();
            (p, file)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn description() -> Description {
        let xml = std::fs::read_to_string(crate::workspace_root().join(MODEL_DESCRIPTION)).unwrap();
        read_description(&xml).unwrap()
    }

    #[test]
    fn the_description_gives_units_from_attributes_and_types() {
        let d = description();
        assert_eq!(d.model_identifier, "Rotorcraft");
        let v = |n: &str| d.variables.iter().find(|v| v.name == n).unwrap().clone();
        assert_eq!(v("q").unit, "rad/s");
        assert_eq!(v("q").display_unit, "deg/s");
        assert_eq!(v("V_trim").display_unit, "kt");
        assert_eq!(v("h").display_unit, "ft");
        assert_eq!(v("N_V").kind, "Integer");
        assert_eq!(v("N_V").start, "10");
        assert_eq!(v("a_z").unit, "m/s2");
        assert_eq!(v("trim_converged").causality, "output");
    }

    #[test]
    fn the_documentation_lists_every_variable_with_its_unit() {
        let d = description();
        let html = documentation(
            &d,
            &["aw09".into(), "bo105".into()],
            "FMI 2.0 Co-Simulation",
            "<p>platforms</p>",
        );
        assert!(html.contains("<p>platforms</p>"));
        for v in &d.variables {
            assert!(
                html.contains(&format!("<code>{}</code>", v.name)),
                "{}",
                v.name
            );
        }
        assert!(html.contains("rad/s (display deg/s)"));
        assert!(html.contains("simulate_fmu"));
        assert!(
            html.contains("start_values={\"aircraft\": \"bo105\""),
            "braces unescaped"
        );
    }

    #[test]
    fn the_arguments_choose_the_states_and_the_directory() {
        let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let t = MeTarget::from_args(&args(&["--aircraft", "aw09", "--n-v", "0", "--out", "d"]))
            .unwrap();
        assert_eq!((t.aircraft.as_str(), t.n_v), ("aw09", 0));
        assert_eq!(t.out_dir, Some(PathBuf::from("d")));
        assert_eq!(MeTarget::from_args(&[]).unwrap().out_dir, None);
        let e = MeTarget::from_args(&args(&["--out"])).unwrap_err();
        assert!(e.contains("--out needs a value"), "{e}");
    }
}
