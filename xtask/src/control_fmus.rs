//! `cargo xtask fmu` also packs the FMUs of the closed loop: `target/fmu/Turbulence.fmu` and
//! `target/fmu/Autopilot.fmu` (FMI 2.0 Co-Simulation) and their FMI 3.0 builds
//! `Turbulence3.fmu` and `Autopilot3.fmu` (the naming of `Rotorcraft3.fmu`), each binary a thin
//! cdylib crate over its model's crate (`fmus/turbulence-fmi2` and `-fmi3` over
//! `fmus/turbulence`, the same for the autopilot), built by the plain workspace build
//! ([`crate::fmu::build_binaries`]), with its own description (`modelDescription/<Id>.xml`; the FMI 3.0 one generated
//! from it by [`crate::fmi3_description`]) and its documentation.

use std::path::PathBuf;

use crate::cross::CrossBuilds;
use crate::packaging::{
    documentation_page, html_escape, read_description, target_dir, Archive, Description, FmiVersion,
};
use crate::Ctx;

/// One FMU of the closed loop: the library file stem of its binaries (its binary crates
/// `fmus/<stem>-fmi2` and `fmus/<stem>-fmi3` build `lib<stem>_fmi2.so` and `lib<stem>_fmi3.so`),
/// its description and what its documentation says beyond the variable table (HTML).
struct ControlFmu {
    library: &'static str,
    description: &'static str,
    about: &'static str,
}

const FMUS: &[ControlFmu] = &[
    ControlFmu {
        library: "turbulence",
        description: "modelDescription/Turbulence.xml",
        about: r#"<p>Dryden turbulence of MIL-F-8785C / MIL-HDBK-1797, low-altitude forms: sigma_w =
0.1 <code>W20</code>, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4, L_w = h,
L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (h in ft, clamped to 10 .. 1000 ft). u is a
first-order filter, v and w second order, driven by seeded white noise and advanced exactly over
each communication step (any step size), so the sequence has exactly the Dryden
autocorrelation at the communication points. The time scales use max(|V|, <code>V_min</code>).
Connect <code>V</code>, <code>h</code>, <code>psi</code> from the rotorcraft's <code>V_T</code>,
<code>h</code>, <code>psi</code>, and <code>wind_N</code>, <code>wind_E</code>,
<code>wind_D</code> to the rotorcraft inputs of the same names. The same <code>seed</code> and
the same steps give the same turbulence.</p>
<pre>
from fmpy import simulate_fmu
r = simulate_fmu("Turbulence.fmu", stop_time=60.0, output_interval=0.01,
                 start_values={"seed": 3, "V": 30.9, "h": 100.0},
                 output=["wind_N", "wind_E", "wind_D"])
</pre>
"#,
    },
    ControlFmu {
        library: "autopilot",
        description: "modelDescription/Autopilot.xml",
        about: r#"<p>Stability and control augmentation with attitude, heading and altitude hold:
d_theta1s = -(K_theta e_theta + Ki_theta int e_theta + K_q q), d_theta1c = K_phi e_phi +
Ki_phi int e_phi + K_p p, d_theta0tr = K_psi e_psi + Ki_psi int e_psi + K_r r, d_theta0 =
-(K_h e_h + Ki_h int e_h + K_hdot h_dot) (h_dot: the climb rate input, the rotorcraft's
<code>h_dot</code>), e = measured - reference, the heading error
wrapped to (-pi, pi]; outputs saturated to the <code>limit_*</code> parameters, integrators
stopped while their output is saturated (conditional integration). The signs are those of the
rotorcraft's control derivatives; the default gains hold the AW09 in hover and at 60 kt with
real and virtual blades. With <code>capture_references</code> the references are the inputs at
the first doStep. The outputs are direct feedthrough of the inputs set at a communication
point; doStep advances the integrators. Connect the inputs from the rotorcraft outputs of the
same names and the outputs to the rotorcraft inputs of the same names.</p>
"#,
    },
];

/// Pack each in FMI 2.0 and FMI 3.0 (the binaries built); returns their paths.
pub fn package(ctx: &Ctx, cross: &CrossBuilds) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    for f in FMUS {
        out.push(package_one(ctx, f, FmiVersion::V2, cross)?);
        out.push(package_one(ctx, f, FmiVersion::V3, cross)?);
    }
    Ok(out)
}

fn package_one(
    ctx: &Ctx,
    f: &ControlFmu,
    version: FmiVersion,
    cross: &CrossBuilds,
) -> Result<PathBuf, String> {
    let library =
        target_dir(ctx)
            .join("release")
            .join(format!("lib{}_{}.so", f.library, version.prefix()));
    let xml_path = ctx.root.join(f.description);
    let xml2 = std::fs::read_to_string(&xml_path)
        .map_err(|e| format!("cannot read {}: {e}", xml_path.display()))?;
    let xml = match version {
        FmiVersion::V2 => xml2,
        FmiVersion::V3 => crate::fmi3_description::to_fmi3_of(&xml2, f.description)
            .map_err(|e| format!("{} to FMI 3.0: {e}", f.description))?,
    };
    let d = read_description(&xml).map_err(|e| format!("{}: {e}", f.description))?;
    let archive = Archive::new(&xml, f.description, &library, version)?;
    let lib = format!("{}_{}", f.library, version.prefix());
    cross
        .add_to(archive, &lib, &d.model_identifier, version)?
        .documentation(documentation(
            &d,
            &format!("{}{}", f.about, cross.platforms_html(version)),
            version,
        ))
        .write(&crate::packaging::fmu_dir(ctx))
}

/// `documentation/index.html`: what the FMU is, `about`, the variables.
fn documentation(d: &Description, about: &str, version: FmiVersion) -> String {
    let standard = match version {
        FmiVersion::V2 => "FMI 2.0 Co-Simulation, GUID",
        FmiVersion::V3 => "FMI 3.0 Co-Simulation, instantiation token",
    };
    let intro = format!(
        "<p>{description}. {standard} <code>{guid}</code>.</p>\n{about}\n",
        description = html_escape(&d.description),
        guid = html_escape(&d.guid),
    );
    documentation_page(d, &intro)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_documentation_lists_every_variable() {
        for f in FMUS {
            let xml = std::fs::read_to_string(crate::workspace_root().join(f.description)).unwrap();
            let d = read_description(&xml).unwrap();
            let html = documentation(&d, f.about, FmiVersion::V2);
            for v in &d.variables {
                assert!(
                    html.contains(&format!("<code>{}</code>", v.name)),
                    "{}",
                    v.name
                );
            }
            assert!(html.contains("m/s (display kt)"), "{}", f.description);
        }
    }
}
