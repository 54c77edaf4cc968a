//! Build script: turns `modelDescription/modelDescription.xml`, the one source of truth for the
//! FMU interface, into `$OUT_DIR/model_variables.rs` (GUID, model identifier, log categories, one
//! `VR_<NAME>` constant per variable, the `VARIABLES` table, and the map between value references
//! and the Rust enums that serve them), included by `src/fmi/rotorcraft/variables.rs`.
//!
//! The build fails with a message naming the problem if the file breaks one of the exporter's
//! checks (`fmi_export_build::model_description::check`: well-formedness, unique names, value
//! references and constant names, legal causality/variability/initial/start combinations,
//! defined units and display units, a complete `<ModelStructure>`), if an angle, rate, speed or
//! length is not displayed in deg, deg/s, kt or ft (`DEG_KT_FT`), or if a variable has no Rust
//! variant of the right type to serve it: parameters, inputs and trim and kinematic outputs in
//! `src/fmi/rotorcraft/names.rs`, continuous outputs in
//! `src/physics/output_names.rs` (both read as text). The reverse, a Rust variant with no
//! variable, fails to compile: the generated `Variable::value_reference` is one exhaustive `match`.

use std::fmt::Write as _;
use std::path::Path;

use fmi_export_build::model_description::{
    check, generate_table, parse, require_display_units, ModelDescription, DEG_KT_FT,
};

const MODEL_DESCRIPTION: &str = "modelDescription/modelDescription.xml";
/// The Rust enums that serve the variables, read as text (see [`rust_variants`]).
const NAMES_RS: &str = "src/fmi/rotorcraft/names.rs";
const OUTPUT_NAMES_RS: &str = "src/physics/output_names.rs";

/// One variant of a Rust enum that serves variables: `Variant => "name", Kind`.
struct RustVariant {
    enum_name: String,
    variant: String,
    name: String,
    /// The declared FMI type; `None` for `Output` (all Real).
    kind: Option<String>,
}

fn main() {
    for f in [MODEL_DESCRIPTION, NAMES_RS, OUTPUT_NAMES_RS, "build.rs"] {
        println!("cargo:rerun-if-changed={f}");
    }

    let manifest_dir = std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR not set");
    let read = |file: &str| {
        std::fs::read_to_string(Path::new(&manifest_dir).join(file))
            .map_err(|e| format!("{file}: cannot read it: {e}"))
    };
    let result = read(MODEL_DESCRIPTION)
        .and_then(|text| parse(&text))
        .and_then(|md| check(&md).map(|()| md))
        .and_then(|md| require_display_units(&md, DEG_KT_FT).map(|()| md))
        .map_err(|msg| format!("{MODEL_DESCRIPTION}: {msg}"))
        .and_then(|md| {
            let mut variants = rust_variants(&read(NAMES_RS)?, "fmu_names!", None)
                .map_err(|e| format!("{NAMES_RS}: {e}"))?;
            variants.extend(
                rust_variants(&read(OUTPUT_NAMES_RS)?, "outputs!", Some("Output"))
                    .map_err(|e| format!("{OUTPUT_NAMES_RS}: {e}"))?,
            );
            let served = serve(&md, &variants)?;
            Ok(generate(&md, &served))
        });
    let code = match result {
        Ok(code) => code,
        Err(msg) => {
            eprintln!("error: {msg}");
            std::process::exit(1);
        }
    };

    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR not set");
    let out = Path::new(&out_dir).join("model_variables.rs");
    std::fs::write(&out, code).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}

/// The variants of the Rust enums in `text` that serve variables: the lines
/// `Variant => "name", ...;` between the line that starts with `marker` (a macro invocation)
/// and the next line that is only `}`. Inside, `pub enum Name {` lines name the enum of the
/// entries that follow (the entries' third field is then their FMI type); `default_enum`
/// names it when there is no such line (the entries' further fields are not read).
fn rust_variants(
    text: &str,
    marker: &str,
    default_enum: Option<&str>,
) -> Result<Vec<RustVariant>, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .skip_while(|(_, l)| !l.starts_with(marker));
    if lines.next().is_none() {
        return Err(format!("no line starting with `{marker}`"));
    }
    let mut enum_name = default_enum.map(str::to_string);
    let mut out = Vec::new();
    for (n, line) in lines {
        let t = line.trim();
        if line == "}" {
            break;
        }
        if let Some(rest) = t.strip_prefix("pub enum ") {
            enum_name = Some(rest.trim_end_matches('{').trim().to_string());
            continue;
        }
        let Some((variant, rest)) = t.split_once(" => \"") else {
            continue;
        };
        let bad = || format!("line {}: expected `Variant => \"name\", ...;`", n + 1);
        let (name, rest) = rest.split_once('"').ok_or_else(bad)?;
        let kind = match default_enum {
            Some(_) => None,
            None => Some(
                rest.trim_start_matches(',')
                    .trim()
                    .trim_end_matches(';')
                    .trim()
                    .to_string(),
            ),
        };
        out.push(RustVariant {
            enum_name: enum_name.clone().ok_or_else(bad)?,
            variant: variant.trim().to_string(),
            name: name.to_string(),
            kind,
        });
    }
    if out.is_empty() {
        return Err(format!("no `Variant => \"name\"` entries after `{marker}`"));
    }
    Ok(out)
}

/// For each variable in XML order, the Rust path of the variant that serves it
/// (`Variable::Output(Output::U)`); errors name a variable with no variant of the right enum and
/// type.
fn serve(md: &ModelDescription, variants: &[RustVariant]) -> Result<Vec<String>, String> {
    md.variables
        .iter()
        .map(|v| {
            let enums: &[&str] = match v.causality {
                "parameter" => &["Parameter"],
                "input" => &["Input"],
                "output" => &["Output", "TrimOutput", "KinematicOutput"],
                other => {
                    return Err(format!(
                        "{MODEL_DESCRIPTION}: variable `{}`: causality {other} is not served by this FMU",
                        v.name
                    ))
                }
            };
            let r = variants
                .iter()
                .find(|r| r.name == v.name && enums.contains(&r.enum_name.as_str()))
                .ok_or_else(|| {
                    format!(
                        "{MODEL_DESCRIPTION}: variable `{}` ({}) has no Rust variant to serve it: \
                         add `Variant => \"{}\", ...` to enum {} ({})",
                        v.name,
                        v.causality,
                        v.name,
                        enums.join(" or "),
                        if v.causality == "output" {
                            format!("{OUTPUT_NAMES_RS} or {NAMES_RS}")
                        } else {
                            NAMES_RS.to_string()
                        }
                    )
                })?;
            let kind = r.kind.as_deref().unwrap_or("Real");
            if kind != v.kind {
                return Err(format!(
                    "variable `{}` is {} in {MODEL_DESCRIPTION} but {}::{} is declared {kind}",
                    v.name, v.kind, r.enum_name, r.variant
                ));
            }
            let wrapper = match r.enum_name.as_str() {
                "TrimOutput" => "Trim",
                "KinematicOutput" => "Kinematic",
                e => e,
            };
            Ok(format!("Variable::{wrapper}({}::{})", r.enum_name, r.variant))
        })
        .collect()
}

fn generate(md: &ModelDescription, served: &[String]) -> String {
    let mut s = generate_table(md, "crate::fmi::core::table", MODEL_DESCRIPTION);
    let w = &mut s;
    w.push_str(
        r#"use crate::fmi::rotorcraft::names::{Input, KinematicOutput, Parameter, TrimOutput};
use crate::physics::output_names::Output;

/// What a value reference designates: the Rust variant that serves the variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variable {
    /// A parameter.
    Parameter(Parameter),
    /// An input (control increment).
    Input(Input),
    /// A continuous output of the model.
    Output(Output),
    /// An output of the initialization trim.
    Trim(TrimOutput),
    /// A continuous output the FMU derives from the state (the climb rate).
    Kinematic(KinematicOutput),
}

"#,
    );
    writeln!(
        w,
        "/// The variable with this value reference, or `None` if the FMU has none."
    )
    .unwrap();
    writeln!(
        w,
        "pub fn variable(value_reference: u32) -> Option<Variable> {{"
    )
    .unwrap();
    writeln!(w, "    match value_reference {{").unwrap();
    for (v, path) in md.variables.iter().zip(served) {
        writeln!(w, "        {} => Some({path}),", v.value_reference).unwrap();
    }
    writeln!(w, "        _ => None,").unwrap();
    writeln!(w, "    }}").unwrap();
    writeln!(w, "}}").unwrap();
    writeln!(w).unwrap();
    writeln!(w, "impl Variable {{").unwrap();
    writeln!(
        w,
        "    /// The value reference (exhaustive: a variant with no XML variable does not compile)."
    )
    .unwrap();
    writeln!(w, "    pub fn value_reference(self) -> u32 {{").unwrap();
    writeln!(w, "        match self {{").unwrap();
    for (v, path) in md.variables.iter().zip(served) {
        writeln!(w, "            {path} => {},", v.value_reference).unwrap();
    }
    writeln!(w, "        }}").unwrap();
    writeln!(w, "    }}").unwrap();
    writeln!(w).unwrap();
    writeln!(w, "    /// The table entry of the variable.").unwrap();
    writeln!(w, "    pub fn info(self) -> &'static VariableInfo {{").unwrap();
    writeln!(w, "        match self {{").unwrap();
    for (i, path) in served.iter().enumerate() {
        writeln!(w, "            {path} => &VARIABLES[{i}],").unwrap();
    }
    writeln!(w, "        }}").unwrap();
    writeln!(w, "    }}").unwrap();
    writeln!(w, "}}").unwrap();
    s
}
