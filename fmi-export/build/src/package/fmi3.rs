//! The FMI 3.0 model description, generated from the FMI 2.0 one (the one source of truth):
//! the same variables with the same value references, units, types, starts and descriptions,
//! in FMI 3.0 form, so that one model serves both versions from one description.
//!
//! The translation: `guid` -> `instantiationToken`; `<CoSimulation>` with the FMI 3.0 names
//! of its capability flags (`canGetAndSetFMUState`, `providesDirectionalDerivatives`, ...) and
//! the model identifier + "3"; `<SimpleType><Real>` -> `<Float64Type>`; `<ScalarVariable>` with
//! `<Real|Integer|Boolean|String>` -> `<Float64|Int32|Boolean|String>` (a String start becomes a
//! `<Start value=...>` child); the independent variable `time` (value reference 0, which FMI 3.0
//! requires) first; `<ModelStructure>` `<Unknown index=i dependencies=j k>` ->
//! `<Output|InitialUnknown valueReference=vr(i) dependencies=vr(j) vr(k)>`; "fmi2" in the log
//! category descriptions -> "fmi3".

use quick_xml::events::Event;
use quick_xml::Reader;

/// The value reference of `time` in the FMI 3.0 description (the core serves it).
pub const TIME_VALUE_REFERENCE: u32 = 0;

/// An element of a model description: name, attributes, children (text is dropped).
#[derive(Debug, Clone, Default)]
pub struct Element {
    /// The tag.
    pub name: String,
    /// The attributes (name, unescaped value), in document order.
    pub attrs: Vec<(String, String)>,
    /// The child elements, in document order.
    pub children: Vec<Element>,
}

impl Element {
    /// An element with these attributes and no children.
    pub fn new(name: &str, attrs: &[(&str, String)]) -> Element {
        Element {
            name: name.into(),
            attrs: attrs
                .iter()
                .map(|(k, v)| ((*k).into(), v.clone()))
                .collect(),
            children: Vec::new(),
        }
    }

    /// The value of attribute `key`, if present.
    pub fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The first child named `name`.
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    /// The first child named `name`, mutable.
    pub fn child_mut(&mut self, name: &str) -> Option<&mut Element> {
        self.children.iter_mut().find(|c| c.name == name)
    }

    /// Set attribute `key` (replacing it if present).
    pub fn set(&mut self, key: &str, value: String) {
        match self.attrs.iter_mut().find(|(k, _)| k == key) {
            Some(a) => a.1 = value,
            None => self.attrs.push((key.into(), value)),
        }
    }

    /// The element as indented XML.
    pub fn write(&self, indent: usize, out: &mut String) {
        let pad = " ".repeat(indent);
        if self.children.is_empty() {
            out.push_str(&format!("{pad}<{}{}/>\n", self.name, attrs(&self.attrs)));
        } else {
            out.push_str(&format!("{pad}<{}{}>\n", self.name, attrs(&self.attrs)));
            for c in &self.children {
                c.write(indent + 2, out);
            }
            out.push_str(&format!("{pad}</{}>\n", self.name));
        }
    }
}

/// The `<fmiModelDescription>` element of `xml`.
pub fn parse(xml: &str) -> Result<Element, String> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut stack: Vec<Element> = vec![Element::default()];
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("not well formed: {e}"))?;
        let (e, empty) = match event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                let done = stack.pop().ok_or("unbalanced end tag")?;
                stack
                    .last_mut()
                    .ok_or("unbalanced end tag")?
                    .children
                    .push(done);
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let mut el = Element {
            name: String::from_utf8_lossy(e.name().as_ref()).into_owned(),
            ..Default::default()
        };
        for a in e.attributes() {
            let a = a.map_err(|err| format!("bad attribute in <{}>: {err}", el.name))?;
            let v = a
                .unescape_value()
                .map_err(|err| format!("bad attribute value in <{}>: {err}", el.name))?;
            el.attrs.push((
                String::from_utf8_lossy(a.key.as_ref()).into_owned(),
                v.into_owned(),
            ));
        }
        if empty {
            stack.last_mut().expect("root").children.push(el);
        } else {
            stack.push(el);
        }
    }
    let root = stack.pop().ok_or("empty document")?;
    root.children
        .into_iter()
        .find(|c| c.name == "fmiModelDescription")
        .ok_or_else(|| "no <fmiModelDescription>".to_string())
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// ` key="value"` for each pair.
fn attrs(pairs: &[(String, String)]) -> String {
    pairs
        .iter()
        .map(|(k, v)| format!(" {k}=\"{}\"", escape(v)))
        .collect()
}

/// The FMI 3.0 type element of an FMI 2.0 one.
fn fmi3_type(kind: &str) -> Result<&'static str, String> {
    Ok(match kind {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        "String" => "String",
        other => return Err(format!("type <{other}> has no FMI 3.0 translation here")),
    })
}

/// The FMI 2.0 CoSimulation and ModelExchange flags and their FMI 3.0 names (flags FMI 3.0 dropped are left out).
const CS_FLAGS: &[(&str, &str)] = &[
    ("needsExecutionTool", "needsExecutionTool"),
    (
        "canBeInstantiatedOnlyOncePerProcess",
        "canBeInstantiatedOnlyOncePerProcess",
    ),
    ("canGetAndSetFMUstate", "canGetAndSetFMUState"),
    ("canSerializeFMUstate", "canSerializeFMUState"),
    (
        "providesDirectionalDerivative",
        "providesDirectionalDerivatives",
    ),
    (
        "providesDirectionalDerivative",
        "providesAdjointDerivatives",
    ),
    (
        "canHandleVariableCommunicationStepSize",
        "canHandleVariableCommunicationStepSize",
    ),
    ("maxOutputDerivativeOrder", "maxOutputDerivativeOrder"),
];

/// The FMI 3.0 model description of the FMI 2.0 one `xml2`, read from `source` (a path named
/// in the generated file's header comment). The model identifier gets a "3" (`Model3.so` beside
/// `Model.so`).
pub fn to_fmi3(xml2: &str, source: &str) -> Result<String, String> {
    let root = parse(xml2)?;
    if root.attr("fmiVersion") != Some("2.0") {
        return Err("expected an fmiVersion=\"2.0\" description".into());
    }
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&format!(
        "<!-- Generated from {source} (FMI 2.0, the one source of truth; \
         see fmi-export-build, package::fmi3). Do not edit. -->\n"
    ));
    let mut head: Vec<(String, String)> = vec![("fmiVersion".into(), "3.0".into())];
    for (k, v) in &root.attrs {
        match k.as_str() {
            "fmiVersion" | "numberOfEventIndicators" => {}
            "guid" => head.push(("instantiationToken".into(), v.clone())),
            _ => head.push((k.clone(), v.clone())),
        }
    }
    out.push_str(&format!("<fmiModelDescription{}>\n", attrs(&head)));

    let cs = root.child("CoSimulation").ok_or("no <CoSimulation>")?;
    let id = cs.attr("modelIdentifier").ok_or("no modelIdentifier")?;
    let flags_of = |e: &Element| {
        let mut flags: Vec<(String, String)> = vec![("modelIdentifier".into(), format!("{id}3"))];
        for (from, to) in CS_FLAGS {
            if let Some(v) = e.attr(from) {
                flags.push(((*to).into(), v.into()));
            }
        }
        flags
    };
    if let Some(me) = root.child("ModelExchange") {
        let mut flags = flags_of(me);
        flags.push(("needsCompletedIntegratorStep".into(), "true".into()));
        flags.push(("providesEvaluateDiscreteStates".into(), "false".into()));
        out.push_str(&format!("  <ModelExchange{}/>\n", attrs(&flags)));
    }
    let mut flags = flags_of(cs);
    for off in [
        "hasEventMode",
        "providesIntermediateUpdate",
        "canReturnEarlyAfterIntermediateUpdate",
        "providesEvaluateDiscreteStates",
    ] {
        flags.push((off.into(), "false".into()));
    }
    out.push_str(&format!("  <CoSimulation{}/>\n", attrs(&flags)));

    for section in &root.children {
        match section.name.as_str() {
            "UnitDefinitions" => {
                out.push_str("  <UnitDefinitions>\n");
                for unit in &section.children {
                    out.push_str(&format!("    <Unit{}>\n", attrs(&unit.attrs)));
                    for c in &unit.children {
                        out.push_str(&format!("      <{}{}/>\n", c.name, attrs(&c.attrs)));
                    }
                    out.push_str("    </Unit>\n");
                }
                out.push_str("  </UnitDefinitions>\n");
            }
            "TypeDefinitions" => {
                out.push_str("  <TypeDefinitions>\n");
                for t in &section.children {
                    let inner = t.children.first().ok_or("a <SimpleType> has no type")?;
                    let mut a = t.attrs.clone();
                    a.extend(inner.attrs.iter().cloned());
                    out.push_str(&format!(
                        "    <{}Type{}/>\n",
                        fmi3_type(&inner.name)?,
                        attrs(&a)
                    ));
                }
                out.push_str("  </TypeDefinitions>\n");
            }
            "LogCategories" => {
                out.push_str("  <LogCategories>\n");
                for c in &section.children {
                    let a: Vec<(String, String)> = c
                        .attrs
                        .iter()
                        .map(|(k, v)| (k.clone(), v.replace("fmi2", "fmi3")))
                        .collect();
                    out.push_str(&format!("    <Category{}/>\n", attrs(&a)));
                }
                out.push_str("  </LogCategories>\n");
            }
            "DefaultExperiment" => {
                out.push_str(&format!(
                    "  <DefaultExperiment{}/>\n",
                    attrs(&section.attrs)
                ));
            }
            _ => {}
        }
    }

    let vars = root.child("ModelVariables").ok_or("no <ModelVariables>")?;
    let vrs: Vec<String> = vars
        .children
        .iter()
        .map(|v| v.attr("valueReference").unwrap_or_default().to_string())
        .collect();
    // 1-based index -> value reference.
    let vr_of = |index: &str| -> Result<String, String> {
        let i: usize = index
            .parse()
            .map_err(|_| format!("bad variable index \"{index}\""))?;
        vrs.get(i.wrapping_sub(1))
            .cloned()
            .ok_or_else(|| format!("variable index {i} has no variable"))
    };
    // `time` takes the type `Time` (unit s) where the source defines it (the rotorcraft's);
    // the closed-loop FMUs' descriptions have no such type and no unit s.
    let has_time_type = root.child("TypeDefinitions").is_some_and(|t| {
        t.children
            .iter()
            .any(|c| c.name == "SimpleType" && c.attr("name") == Some("Time"))
    });
    let time_type = if has_time_type {
        " declaredType=\"Time\""
    } else {
        ""
    };
    out.push_str("  <ModelVariables>\n");
    out.push_str(&format!(
        "    <Float64 name=\"time\" valueReference=\"{TIME_VALUE_REFERENCE}\" \
         causality=\"independent\" variability=\"continuous\" description=\"Simulation time, s\"\
         {time_type}/>\n"
    ));
    for v in &vars.children {
        let ty = v.children.first().ok_or("a <ScalarVariable> has no type")?;
        let mut a = v.attrs.clone();
        let mut string_start = None;
        for (k, val) in &ty.attrs {
            if ty.name == "String" && k == "start" {
                string_start = Some(val.clone());
            } else if k == "derivative" {
                a.push((k.clone(), vr_of(val)?));
            } else {
                a.push((k.clone(), val.clone()));
            }
        }
        let kind = fmi3_type(&ty.name)?;
        match string_start {
            Some(s) => out.push_str(&format!(
                "    <{kind}{}>\n      <Start value=\"{}\"/>\n    </{kind}>\n",
                attrs(&a),
                escape(&s)
            )),
            None => out.push_str(&format!("    <{kind}{}/>\n", attrs(&a))),
        }
    }
    out.push_str("  </ModelVariables>\n");

    let unknowns = |e: &Element, tag: &str| -> Result<String, String> {
        let mut s = String::new();
        for u in &e.children {
            let mut a = vec![(
                "valueReference".to_string(),
                vr_of(u.attr("index").ok_or("an <Unknown> has no index")?)?,
            )];
            if let Some(d) = u.attr("dependencies") {
                let deps: Result<Vec<String>, String> = d.split_whitespace().map(vr_of).collect();
                a.push(("dependencies".into(), deps?.join(" ")));
            }
            if let Some(k) = u.attr("dependenciesKind") {
                a.push(("dependenciesKind".into(), k.into()));
            }
            s.push_str(&format!("    <{tag}{}/>\n", attrs(&a)));
        }
        Ok(s)
    };
    let ms = root.child("ModelStructure").ok_or("no <ModelStructure>")?;
    out.push_str("  <ModelStructure>\n");
    if let Some(o) = ms.child("Outputs") {
        out.push_str(&unknowns(o, "Output")?);
    }
    if let Some(d) = ms.child("Derivatives") {
        out.push_str(&unknowns(d, "ContinuousStateDerivative")?);
    }
    if let Some(i) = ms.child("InitialUnknowns") {
        out.push_str(&unknowns(i, "InitialUnknown")?);
    }
    out.push_str("  </ModelStructure>\n");
    out.push_str("</fmiModelDescription>\n");
    Ok(out)
}
