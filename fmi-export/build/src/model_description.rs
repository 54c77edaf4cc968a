//! The model-description reader, checker and variable-table generator, for build scripts:
//! FMI 2.0 well-formedness, unique names and value references, legal causality / variability /
//! initial / start combinations, units and display units, a complete `<ModelStructure>`, the
//! log categories the core uses and a default experiment ([`check`]); optionally a required
//! display unit per unit ([`require_display_units`], e.g. [`DEG_KT_FT`]). A problem is an
//! error naming it.
//!
//! [`generate_for_fmu`] is the whole build script of a model with a plain variable table;
//! a model that maps variables to its own Rust enums uses [`parse`], [`check`] and
//! [`generate_table`] and writes the rest of its table itself.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// (unit, required display unit): angles, rates, speeds and lengths displayed in deg, deg/s,
/// kt and ft (the rotorcraft workspace's convention, not an FMI rule; see
/// [`require_display_units`]).
pub const DEG_KT_FT: &[(&str, &str)] = &[
    ("rad", "deg"),
    ("rad/s", "deg/s"),
    ("m/s", "kt"),
    ("m", "ft"),
];

/// One `<ScalarVariable>` of an FMI 2.0 model description.
#[derive(Debug, Clone)]
pub struct Variable {
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub value_reference: u32,
    /// The type element: `Real`, `Integer`, `Boolean` or `String`.
    pub kind: &'static str,
    /// `causality` (default `local`).
    pub causality: &'static str,
    /// `variability` (default `continuous`).
    pub variability: &'static str,
    /// `start` of the type element, if any.
    pub start: Option<String>,
    /// `initial`, if given.
    pub initial: Option<String>,
    /// `declaredType` of a Real, if any.
    pub declared_type: Option<String>,
    /// `unit` of a Real, if given on the variable.
    pub unit: Option<String>,
    /// `displayUnit` of a Real, if given on the variable.
    pub display_unit: Option<String>,
    /// `description`.
    pub description: String,
}

/// What the checker and the generators read from an FMI 2.0 model description.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// `guid` of `<fmiModelDescription>`.
    pub guid: String,
    /// `modelName`.
    pub model_name: String,
    /// `fmiVersion`.
    pub fmi_version: String,
    /// `modelIdentifier` of `<CoSimulation>`.
    pub model_identifier: String,
    /// The variables, in XML order.
    pub variables: Vec<Variable>,
    /// 1-based ScalarVariable indices listed in ModelStructure/Outputs.
    pub outputs: Vec<usize>,
    /// 1-based ScalarVariable indices listed in ModelStructure/InitialUnknowns.
    pub initial_unknowns: Vec<usize>,
    /// Unit name -> its display unit names.
    pub units: BTreeMap<String, Vec<String>>,
    /// SimpleType name -> (unit, displayUnit) of its Real element.
    pub types: BTreeMap<String, (Option<String>, Option<String>)>,
    /// (name, description) of each log category, in XML order.
    pub log_categories: Vec<(String, String)>,
    /// Whether there is a `<DefaultExperiment>`.
    pub default_experiment: bool,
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

/// Read an FMI 2.0 model description (well-formedness and the attribute values FMI allows;
/// [`check`] does the rest).
pub fn parse(text: &str) -> Result<ModelDescription, String> {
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
        units: BTreeMap::new(),
        types: BTreeMap::new(),
        log_categories: Vec::new(),
        default_experiment: false,
    };
    // The Unit and the SimpleType being read.
    let mut current_unit: Option<String> = None;
    let mut simple_type: Option<String> = None;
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
            ("fmiModelDescription", "DefaultExperiment") => md.default_experiment = true,
            ("UnitDefinitions", "Unit") => {
                let unit = attr(&e, "name")?.ok_or("a <Unit> has no name")?;
                md.units.insert(unit.clone(), Vec::new());
                current_unit = Some(unit);
            }
            ("Unit", "DisplayUnit") => {
                let display = attr(&e, "name")?.ok_or("a <DisplayUnit> has no name")?;
                if let Some(list) = current_unit.as_ref().and_then(|u| md.units.get_mut(u)) {
                    list.push(display);
                }
            }
            ("TypeDefinitions", "SimpleType") => {
                simple_type = Some(attr(&e, "name")?.ok_or("a <SimpleType> has no name")?);
            }
            ("SimpleType", "Real") => {
                let name = simple_type.clone().unwrap_or_default();
                md.types
                    .insert(name, (attr(&e, "unit")?, attr(&e, "displayUnit")?));
            }
            ("LogCategories", "Category") => {
                let name = attr(&e, "name")?.ok_or("a log <Category> has no name")?;
                md.log_categories
                    .push((name, attr(&e, "description")?.unwrap_or_default()));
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
                    initial: attr(&e, "initial")?,
                    declared_type: None,
                    unit: None,
                    display_unit: None,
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
                v.declared_type = attr(&e, "declaredType")?;
                v.unit = attr(&e, "unit")?;
                v.display_unit = attr(&e, "displayUnit")?;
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
pub fn const_name(name: &str) -> String {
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

/// Every FMI 2.0 rule the exporter relies on (see the module docs); the first problem found,
/// naming it.
pub fn check(md: &ModelDescription) -> Result<(), String> {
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
        if v.description.trim().is_empty() {
            return Err(format!("variable `{}` has no description", v.name));
        }
        check_combination(v)?;
        check_units(md, v)?;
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
    // FMI 2.0 (2.2.8): InitialUnknowns of a Co-Simulation FMU are the outputs with initial
    // approx or calculated and the calculated parameters, each once, ordered by index.
    let expected: Vec<usize> = md
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (v.causality == "output" && initial_of(v) != "exact")
                || v.causality == "calculatedParameter"
        })
        .map(|(i, _)| i + 1)
        .collect();
    if md.initial_unknowns != expected {
        return Err(format!(
            "<ModelStructure><InitialUnknowns> must list exactly the indices {expected:?} \
             (outputs and calculated parameters, ascending), found {:?}",
            md.initial_unknowns
        ));
    }
    if md.outputs.windows(2).any(|w| w[0] >= w[1]) {
        return Err("<ModelStructure><Outputs> must be ordered by index, each once".into());
    }
    if !md.default_experiment {
        return Err("<DefaultExperiment> is missing".into());
    }
    let categories: Vec<&str> = md.log_categories.iter().map(|c| c.0.as_str()).collect();
    for required in ["logStatusWarning", "logStatusError", "logAll"] {
        if !categories.contains(&required) {
            return Err(format!("<LogCategories> lacks the category {required}"));
        }
    }
    Ok(())
}

/// The effective `initial` attribute (FMI 2.0 table of defaults, 2.2.7).
fn initial_of(v: &Variable) -> &str {
    match (&v.initial, v.causality, v.variability) {
        (Some(i), _, _) => i,
        (None, "parameter", _) | (None, _, "constant") => "exact",
        (None, "calculatedParameter", _) | (None, "output" | "local", _) => "calculated",
        _ => "",
    }
}

/// The legal causality / variability / initial / start combinations of FMI 2.0 (2.2.7).
fn check_combination(v: &Variable) -> Result<(), String> {
    let legal_variability: &[&str] = match v.causality {
        "parameter" | "calculatedParameter" => &["fixed", "tunable"],
        "input" => &["discrete", "continuous"],
        "output" => &["constant", "discrete", "continuous"],
        "independent" => &["continuous"],
        _ => &["constant", "fixed", "tunable", "discrete", "continuous"],
    };
    if !legal_variability.contains(&v.variability) {
        return Err(format!(
            "variable `{}`: causality {} with variability {} is not legal (allowed: {})",
            v.name,
            v.causality,
            v.variability,
            legal_variability.join(", ")
        ));
    }
    if v.variability == "continuous" && !matches!(v.kind, "Real") {
        return Err(format!(
            "variable `{}`: only Real variables may be continuous",
            v.name
        ));
    }
    let legal_initial: &[&str] = match (v.causality, v.variability) {
        ("input" | "independent", _) => &[],
        ("parameter", _) | (_, "constant") => &["exact"],
        ("calculatedParameter", _) => &["calculated", "approx"],
        _ => &["exact", "approx", "calculated"],
    };
    match &v.initial {
        Some(i) if !legal_initial.contains(&i.as_str()) => {
            return Err(format!(
                "variable `{}`: initial=\"{i}\" is not legal for a {} {} variable",
                v.name, v.variability, v.causality
            ))
        }
        _ => {}
    }
    let needs_start = v.causality == "input" || matches!(initial_of(v), "exact" | "approx");
    let forbids_start = v.causality == "independent" || initial_of(v) == "calculated";
    if needs_start && v.start.is_none() {
        return Err(format!("{} `{}` has no start value", v.causality, v.name));
    }
    if forbids_start && v.start.is_some() {
        return Err(format!(
            "variable `{}` is initial=calculated and must not have a start value",
            v.name
        ));
    }
    Ok(())
}

/// Units and display units: defined in <UnitDefinitions>, the display unit one of its unit's.
fn check_units(md: &ModelDescription, v: &Variable) -> Result<(), String> {
    if v.kind != "Real" {
        return Ok(());
    }
    let declared = match &v.declared_type {
        Some(t) => Some(
            md.types
                .get(t)
                .ok_or_else(|| format!("variable `{}`: unknown declaredType {t}", v.name))?,
        ),
        None => None,
    };
    let unit = v.unit.as_ref().or(declared.and_then(|d| d.0.as_ref()));
    let display = v
        .display_unit
        .as_ref()
        .or(declared.and_then(|d| d.1.as_ref()));
    let Some(unit) = unit else {
        if display.is_some() {
            return Err(format!(
                "variable `{}` has a displayUnit but no unit",
                v.name
            ));
        }
        return Ok(());
    };
    let displays = md.units.get(unit).ok_or_else(|| {
        format!(
            "variable `{}`: unit {unit} is not in <UnitDefinitions>",
            v.name
        )
    })?;
    if let Some(d) = display {
        if !displays.contains(d) {
            return Err(format!(
                "variable `{}`: displayUnit {d} is not a display unit of {unit}",
                v.name
            ));
        }
    }
    Ok(())
}

/// For each `(unit, display unit)` of `rules`: every Real variable of that unit (its own or its
/// declared type's) names that display unit on the variable itself. An error names the first
/// variable that does not.
pub fn require_display_units(md: &ModelDescription, rules: &[(&str, &str)]) -> Result<(), String> {
    for v in md.variables.iter().filter(|v| v.kind == "Real") {
        let declared = v.declared_type.as_ref().and_then(|t| md.types.get(t));
        let Some(unit) = v.unit.as_ref().or(declared.and_then(|d| d.0.as_ref())) else {
            continue;
        };
        if let Some((_, required)) = rules.iter().find(|(u, _)| u == unit) {
            if v.display_unit.as_deref() != Some(*required) {
                return Err(format!(
                    "variable `{}` (unit {unit}) needs displayUnit=\"{required}\"",
                    v.name
                ));
            }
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

/// The generated table of `md`: GUID, model identifier and name, FMI version, the table types
/// (re-exported from `table_path`, the path of `fmi_export::core::table` as the including crate
/// sees it, e.g. `fmi_export::core::table`), the look-ups by name and value reference, one
/// `VR_<NAME>` constant per variable, `VARIABLES` in XML order and the `LOG_CATEGORIES`.
/// `source` names the XML in the header.
pub fn generate_table(md: &ModelDescription, table_path: &str, source: &str) -> String {
    let mut s = String::new();
    let w = &mut s;
    // `{:?}` of a str is a valid Rust string literal.
    writeln!(w, "// @generated by build.rs from {source}; do not edit.").unwrap();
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
    writeln!(
        w,
        "pub use {table_path}::{{Causality, Variability, VariableInfo, VariableType}};"
    )
    .unwrap();
    w.push_str(
        r#"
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
    writeln!(w).unwrap();

    writeln!(
        w,
        "/// The `<LogCategories>`: (name, description), in XML order."
    )
    .unwrap();
    writeln!(w, "pub const LOG_CATEGORIES: &[(&str, &str)] = &[").unwrap();
    for (name, description) in &md.log_categories {
        writeln!(w, "    ({name:?}, {description:?}),").unwrap();
    }
    writeln!(w, "];").unwrap();
    writeln!(w).unwrap();
    s
}

/// The Rust variant name of a variable: its `_`-separated parts, each with its first letter
/// upper-cased (`V_min` -> `VMin`, `d_theta1s` -> `DTheta1s`, `W20` -> `W20`).
pub fn variant_name(name: &str) -> String {
    name.split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|p| !p.is_empty())
        .map(variant)
        .collect()
}

/// The enum `Var` of every variable of `md`, its discriminant the index in `VARIABLES`, with
/// `ALL`, `of(value_reference)` and `info()`; an error if two names give the same variant.
pub fn generate_enum(md: &ModelDescription) -> Result<String, String> {
    let mut s = String::new();
    let w = &mut s;
    let mut seen: BTreeMap<String, &str> = BTreeMap::new();
    for v in &md.variables {
        let n = variant_name(&v.name);
        if n.is_empty() || n.starts_with(|c: char| c.is_ascii_digit()) {
            return Err(format!("variable `{}` gives no Rust variant name", v.name));
        }
        if let Some(other) = seen.insert(n.clone(), &v.name) {
            return Err(format!(
                "variables `{other}` and `{}` both map to the variant {n}",
                v.name
            ));
        }
    }
    writeln!(
        w,
        "/// Every variable, by name; the discriminant is the index in [`VARIABLES`]."
    )
    .unwrap();
    writeln!(w, "#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]").unwrap();
    writeln!(w, "pub enum Var {{").unwrap();
    for (i, v) in md.variables.iter().enumerate() {
        writeln!(w, "    /// `{}` ({} {}).", v.name, v.causality, v.kind).unwrap();
        writeln!(w, "    {} = {i},", variant_name(&v.name)).unwrap();
    }
    writeln!(w, "}}").unwrap();
    writeln!(w).unwrap();
    writeln!(w, "impl Var {{").unwrap();
    writeln!(w, "    /// Every variable, in XML order.").unwrap();
    writeln!(w, "    pub const ALL: &'static [Var] = &[").unwrap();
    for v in &md.variables {
        writeln!(w, "        Var::{},", variant_name(&v.name)).unwrap();
    }
    writeln!(w, "    ];").unwrap();
    writeln!(w).unwrap();
    writeln!(w, "    /// The variable of a value reference, if any.").unwrap();
    writeln!(w, "    pub fn of(value_reference: u32) -> Option<Var> {{").unwrap();
    writeln!(w, "        match value_reference {{").unwrap();
    for v in &md.variables {
        writeln!(
            w,
            "            {} => Some(Var::{}),",
            v.value_reference,
            variant_name(&v.name)
        )
        .unwrap();
    }
    writeln!(w, "            _ => None,").unwrap();
    writeln!(w, "        }}").unwrap();
    writeln!(w, "    }}").unwrap();
    writeln!(w).unwrap();
    writeln!(w, "    /// The table entry of the variable.").unwrap();
    writeln!(w, "    pub fn info(self) -> &'static VariableInfo {{").unwrap();
    writeln!(w, "        &VARIABLES[self as usize]").unwrap();
    writeln!(w, "    }}").unwrap();
    writeln!(w, "}}").unwrap();
    Ok(s)
}

/// The whole build script of a model with a plain variable table: read and check the model
/// description `xml` (a path relative to the crate; [`check`], then
/// [`require_display_units`] with `display_units`, and value reference 0 left free for FMI
/// 3.0's `time`), write `$OUT_DIR/variables.rs` (its table over `fmi_export::core::table`, from
/// [`generate_table`], and its `Var` enum, from [`generate_enum`]). A problem stops the build
/// with a message naming the file and the problem.
///
/// ```no_run
/// // the `main` of build.rs:
/// fmi_export_build::model_description::generate_for_fmu("modelDescription.xml", &[]);
/// ```
/// and in the crate: `include!(concat!(env!("OUT_DIR"), "/variables.rs"));`.
pub fn generate_for_fmu(xml: &str, display_units: &[(&str, &str)]) {
    println!("cargo:rerun-if-changed={xml}");
    println!("cargo:rerun-if-changed=build.rs");
    let manifest_dir = std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR not set");
    let path = Path::new(&manifest_dir).join(xml);
    let result = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read it: {e}"))
        .and_then(|text| parse(&text))
        .and_then(|md| check(&md).map(|()| md))
        .and_then(|md| require_display_units(&md, display_units).map(|()| md))
        .and_then(|md| {
            if md.variables.iter().any(|v| v.value_reference == 0) {
                return Err("value reference 0 is reserved for `time` (FMI 3.0)".into());
            }
            let table = generate_table(&md, "fmi_export::core::table", xml);
            Ok(table + "\n" + &generate_enum(&md)?)
        });
    let code = match result {
        Ok(code) => code,
        Err(msg) => {
            eprintln!("error: {xml}: {msg}");
            std::process::exit(1);
        }
    };
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR not set");
    let out = Path::new(&out_dir).join("variables.rs");
    std::fs::write(&out, code).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}

#[cfg(test)]
mod tests;
