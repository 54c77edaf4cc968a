//! Build script: turns `modelDescription/modelDescription.xml`, the one source of truth for the
//! FMU interface, into `$OUT_DIR/model_variables.rs` (GUID, model identifier, one `VR_<NAME>`
//! constant per variable and the `VARIABLES` table), included by `src/fmi2/variables.rs`.
//!
//! The build fails with a message naming the problem if the file is not well formed, if a
//! variable name, value reference or generated constant name is duplicated, or if an output is
//! missing from `<ModelStructure><Outputs>` / `<InitialUnknowns>`.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

const MODEL_DESCRIPTION: &str = "modelDescription/modelDescription.xml";

struct Variable {
    name: String,
    value_reference: u32,
    kind: &'static str,
    causality: &'static str,
    variability: &'static str,
    start: Option<String>,
    description: String,
}

struct ModelDescription {
    guid: String,
    model_name: String,
    fmi_version: String,
    model_identifier: String,
    variables: Vec<Variable>,
    /// 1-based ScalarVariable indices listed in ModelStructure/Outputs.
    outputs: Vec<usize>,
    /// 1-based ScalarVariable indices listed in ModelStructure/InitialUnknowns.
    initial_unknowns: Vec<usize>,
}

fn main() {
    println!("cargo:rerun-if-changed={MODEL_DESCRIPTION}");
    println!("cargo:rerun-if-changed=build.rs");

    let manifest_dir = std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR not set");
    let path = Path::new(&manifest_dir).join(MODEL_DESCRIPTION);
    let result = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read it: {e}"))
        .and_then(|text| parse(&text))
        .and_then(|md| check(&md).map(|()| md));
    let md = match result {
        Ok(md) => md,
        Err(msg) => {
            eprintln!("error: {MODEL_DESCRIPTION}: {msg}");
            std::process::exit(1);
        }
    };

    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR not set");
    let out = Path::new(&out_dir).join("model_variables.rs");
    std::fs::write(&out, generate(&md))
        .unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}

/// The value of attribute `key` of `e`, unescaped.
fn attr(e: &BytesStart<'_>, key: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|err| format!("bad attribute in <{}>: {err}", tag(e)))?;
        if a.key.as_ref() == key.as_bytes() {
            let v = a
                .unescape_value()
                .map_err(|err| format!("bad value of {key} in <{}>: {err}", tag(e)))?;
            return Ok(Some(v.into_owned()));
        }
    }
    Ok(None)
}

fn tag(e: &BytesStart<'_>) -> String {
    String::from_utf8_lossy(e.name().as_ref()).into_owned()
}

fn one_of(
    value: &str,
    what: &str,
    allowed: &[&'static str],
    var: &str,
) -> Result<&'static str, String> {
    allowed
        .iter()
        .find(|a| **a == value)
        .copied()
        .ok_or_else(|| {
            format!(
                "variable `{var}`: unknown {what} \"{value}\" (allowed: {})",
                allowed.join(", ")
            )
        })
}

fn parse(text: &str) -> Result<ModelDescription, String> {
    let mut reader = Reader::from_str(text);
    reader.config_mut().trim_text(true);

    let mut md = ModelDescription {
        guid: String::new(),
        model_name: String::new(),
        fmi_version: String::new(),
        model_identifier: String::new(),
        variables: Vec::new(),
        outputs: Vec::new(),
        initial_unknowns: Vec::new(),
    };
    // Element path from the root, to know where an element sits.
    let mut path: Vec<String> = Vec::new();
    // The ScalarVariable being read: its attributes, then its type element.
    let mut current: Option<Variable> = None;
    let mut has_type = false;

    loop {
        let pos = reader.buffer_position();
        let event = reader
            .read_event()
            .map_err(|e| format!("not well formed near byte {pos}: {e}"))?;
        let (e, empty) = match event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                if path.pop().as_deref() == Some("ScalarVariable") {
                    let Some(v) = current.take() else { continue };
                    if !has_type {
                        return Err(format!(
                            "variable `{}` has no type element (Real, Integer, Boolean or String)",
                            v.name
                        ));
                    }
                    md.variables.push(v);
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = tag(&e);
        let parent = path.last().map(String::as_str).unwrap_or("");
        match (parent, name.as_str()) {
            ("", "fmiModelDescription") => {
                md.guid = attr(&e, "guid")?.unwrap_or_default();
                md.model_name = attr(&e, "modelName")?.unwrap_or_default();
                md.fmi_version = attr(&e, "fmiVersion")?.unwrap_or_default();
            }
            ("fmiModelDescription", "CoSimulation") => {
                md.model_identifier = attr(&e, "modelIdentifier")?.unwrap_or_default();
            }
            ("ModelVariables", "ScalarVariable") => {
                let var = attr(&e, "name")?.ok_or_else(|| {
                    format!(
                        "ScalarVariable number {} has no name",
                        md.variables.len() + 1
                    )
                })?;
                let vr = attr(&e, "valueReference")?
                    .ok_or_else(|| format!("variable `{var}` has no valueReference"))?;
                let value_reference = vr
                    .trim()
                    .parse::<u32>()
                    .map_err(|_| format!("variable `{var}`: valueReference \"{vr}\" is not an unsigned 32-bit integer"))?;
                let causality = one_of(
                    attr(&e, "causality")?.as_deref().unwrap_or("local"),
                    "causality",
                    &[
                        "parameter",
                        "calculatedParameter",
                        "input",
                        "output",
                        "local",
                        "independent",
                    ],
                    &var,
                )?;
                let variability = one_of(
                    attr(&e, "variability")?.as_deref().unwrap_or("continuous"),
                    "variability",
                    &["constant", "fixed", "tunable", "discrete", "continuous"],
                    &var,
                )?;
                current = Some(Variable {
                    description: attr(&e, "description")?.unwrap_or_default(),
                    name: var,
                    value_reference,
                    kind: "",
                    causality,
                    variability,
                    start: None,
                });
                has_type = false;
                if empty {
                    return Err(format!(
                        "variable `{}` has no type element",
                        current.unwrap().name
                    ));
                }
            }
            ("ScalarVariable", "Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                let v = current.as_mut().expect("inside a ScalarVariable");
                if has_type {
                    return Err(format!(
                        "variable `{}` has more than one type element",
                        v.name
                    ));
                }
                v.kind = one_of(
                    &name,
                    "type",
                    &["Real", "Integer", "Boolean", "String"],
                    &v.name,
                )?;
                v.start = attr(&e, "start")?;
                has_type = true;
            }
            ("Outputs" | "InitialUnknowns", "Unknown")
                if path.len() >= 2 && path[path.len() - 2] == "ModelStructure" =>
            {
                let idx = attr(&e, "index")?
                    .ok_or_else(|| format!("<{parent}><Unknown> without index"))?;
                let idx = idx.trim().parse::<usize>().map_err(|_| {
                    format!("<{parent}><Unknown index=\"{idx}\">: not a positive integer")
                })?;
                if parent == "Outputs" {
                    md.outputs.push(idx);
                } else {
                    md.initial_unknowns.push(idx);
                }
            }
            _ => {}
        }
        if !empty {
            path.push(name);
        }
    }
    Ok(md)
}

/// The generated constant name: `VR_` + the name upper-cased, non-identifier characters -> `_`.
fn const_name(name: &str) -> String {
    let mut s = String::from("VR_");
    s.extend(name.chars().map(|c| {
        if c.is_ascii_alphanumeric() {
            c.to_ascii_uppercase()
        } else {
            '_'
        }
    }));
    s
}

fn check(md: &ModelDescription) -> Result<(), String> {
    if md.fmi_version != "2.0" {
        return Err(format!(
            "fmiVersion is \"{}\", expected \"2.0\"",
            md.fmi_version
        ));
    }
    if md.guid.trim().is_empty() {
        return Err("the guid attribute of <fmiModelDescription> is missing or empty".into());
    }
    if md.model_identifier.trim().is_empty() {
        return Err("<CoSimulation modelIdentifier=...> is missing or empty".into());
    }
    if md.variables.is_empty() {
        return Err("<ModelVariables> declares no variable".into());
    }
    let mut names = BTreeSet::new();
    let mut vrs: BTreeMap<u32, &str> = BTreeMap::new();
    let mut consts: BTreeMap<String, &str> = BTreeMap::new();
    for v in &md.variables {
        if !names.insert(v.name.as_str()) {
            return Err(format!("duplicate variable name `{}`", v.name));
        }
        if let Some(other) = vrs.insert(v.value_reference, &v.name) {
            return Err(format!(
                "duplicate valueReference {} (variables `{other}` and `{}`)",
                v.value_reference, v.name
            ));
        }
        if let Some(other) = consts.insert(const_name(&v.name), &v.name) {
            return Err(format!(
                "variables `{other}` and `{}` both map to the constant {}",
                v.name,
                const_name(&v.name)
            ));
        }
        if matches!(v.causality, "input" | "parameter") && v.start.is_none() {
            return Err(format!("{} `{}` has no start value", v.causality, v.name));
        }
    }
    for (list, what) in [
        (&md.outputs, "Outputs"),
        (&md.initial_unknowns, "InitialUnknowns"),
    ] {
        for &i in list {
            if i == 0 || i > md.variables.len() {
                return Err(format!(
                    "<ModelStructure><{what}> lists index {i}, but there are {} variables (indices are 1-based)",
                    md.variables.len()
                ));
            }
        }
        for (i, v) in md.variables.iter().enumerate() {
            if v.causality == "output" && !list.contains(&(i + 1)) {
                return Err(format!(
                    "output `{}` (index {}) is missing from <ModelStructure><{what}>",
                    v.name,
                    i + 1
                ));
            }
        }
    }
    for &i in &md.outputs {
        let v = &md.variables[i - 1];
        if v.causality != "output" {
            return Err(format!(
                "<ModelStructure><Outputs> lists index {i} = `{}`, whose causality is {}, not output",
                v.name, v.causality
            ));
        }
    }
    Ok(())
}

fn variant(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_ascii_uppercase().to_string() + c.as_str(),
        None => String::new(),
    }
}

fn generate(md: &ModelDescription) -> String {
    let mut s = String::new();
    let w = &mut s;
    // `{:?}` of a str is a valid Rust string literal.
    writeln!(
        w,
        "// @generated by build.rs from {MODEL_DESCRIPTION}; do not edit."
    )
    .unwrap();
    writeln!(w).unwrap();
    writeln!(
        w,
        "/// `guid` of the model description; fmi2Instantiate must receive exactly this."
    )
    .unwrap();
    writeln!(w, "pub const GUID: &str = {:?};", md.guid).unwrap();
    writeln!(
        w,
        "/// `modelIdentifier` of `<CoSimulation>` (name of the shared library and of the FMU)."
    )
    .unwrap();
    writeln!(
        w,
        "pub const MODEL_IDENTIFIER: &str = {:?};",
        md.model_identifier
    )
    .unwrap();
    writeln!(w, "/// `modelName` of the model description.").unwrap();
    writeln!(w, "pub const MODEL_NAME: &str = {:?};", md.model_name).unwrap();
    writeln!(w, "/// `fmiVersion` of the model description.").unwrap();
    writeln!(w, "pub const FMI_VERSION: &str = {:?};", md.fmi_version).unwrap();
    writeln!(w).unwrap();
    w.push_str(
        r#"/// FMI 2.0 base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VariableType {
    /// `fmi2Real` (f64).
    Real,
    /// `fmi2Integer` (i32).
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

/// FMI 2.0 `causality` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Set by the importer before (fixed) or also during (tunable) the simulation.
    Parameter,
    /// Computed from parameters during initialization.
    CalculatedParameter,
    /// Set by the importer at every communication point.
    Input,
    /// Computed by the FMU, readable by the importer.
    Output,
    /// Internal variable.
    Local,
    /// The independent variable (time).
    Independent,
}

/// FMI 2.0 `variability` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// May change at communication points (parameters only).
    Tunable,
    /// Changes only at events / communication points.
    Discrete,
    /// May change continuously in time.
    Continuous,
}

/// One `<ScalarVariable>` of the model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VariableInfo {
    /// Variable name (the public contract, DESIGN.md section 6).
    pub name: &'static str,
    /// Value reference, unique across all types in this model.
    pub value_reference: u32,
    /// Base type.
    pub kind: VariableType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `start` attribute as written in the XML (e.g. `"10"`, `"true"`, `"bo105"`).
    pub start: Option<&'static str>,
    /// `description` attribute (units, frame, sign convention).
    pub description: &'static str,
}

/// The variable with this name, if any.
pub fn by_name(name: &str) -> Option<&'static VariableInfo> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// The variable with this value reference, if any (references are unique across types).
pub fn by_value_reference(value_reference: u32) -> Option<&'static VariableInfo> {
    VARIABLES.iter().find(|v| v.value_reference == value_reference)
}

"#,
    );
    for v in &md.variables {
        writeln!(
            w,
            "/// Value reference of `{}` ({} {}).",
            v.name, v.causality, v.kind
        )
        .unwrap();
        writeln!(
            w,
            "pub const {}: u32 = {};",
            const_name(&v.name),
            v.value_reference
        )
        .unwrap();
    }
    writeln!(w).unwrap();
    writeln!(
        w,
        "/// All variables, in the order of `<ModelVariables>` (index i here = XML index i + 1)."
    )
    .unwrap();
    writeln!(w, "pub const VARIABLES: &[VariableInfo] = &[").unwrap();
    for v in &md.variables {
        writeln!(w, "    VariableInfo {{").unwrap();
        writeln!(w, "        name: {:?},", v.name).unwrap();
        writeln!(w, "        value_reference: {},", v.value_reference).unwrap();
        writeln!(w, "        kind: VariableType::{},", v.kind).unwrap();
        writeln!(w, "        causality: Causality::{},", variant(v.causality)).unwrap();
        writeln!(
            w,
            "        variability: Variability::{},",
            variant(v.variability)
        )
        .unwrap();
        match &v.start {
            Some(st) => writeln!(w, "        start: Some({st:?}),").unwrap(),
            None => writeln!(w, "        start: None,").unwrap(),
        }
        writeln!(w, "        description: {:?},", v.description).unwrap();
        writeln!(w, "    }},").unwrap();
    }
    writeln!(w, "];").unwrap();
    s
}
