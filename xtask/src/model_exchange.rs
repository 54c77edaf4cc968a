//! The Model Exchange part of the packaged FMI 2.0 description: the continuous states of the
//! model for one aircraft and N_V, which FMI fixes per FMU (see
//! `rotorcraft::fmi::rotorcraft::model_exchange` for the design).
//!
//! The states come from the model itself: the bin `rotorcraft-fmu-states AIRCRAFT N_V` prints
//! them (name, nominal, unit), and `--json` the state list the FMU reads from
//! `resources/model_exchange.json` (it checks at initialization that the model of its
//! parameters has exactly these states). Added to `modelDescription/modelDescription.xml`:
//! `<ModelExchange>` (the flags of `<CoSimulation>` that apply), one local continuous Real
//! `state.<name>` per state (value reference 1001 + i, initial calculated: the trim sets it)
//! and its derivative `der(state.<name>)` (2001 + i), `<Derivatives>`, the states and
//! derivatives in `<InitialUnknowns>`, and the states in every output's dependencies (in Model
//! Exchange the outputs depend on the states).

use crate::fmi3_description::{parse, Element};

/// Value reference of state i: `STATE_VR0 + i` (as `rotorcraft::fmi::rotorcraft::model_exchange`).
pub const STATE_VR0: u32 = 1001;
/// Value reference of the derivative of state i.
pub const DERIVATIVE_VR0: u32 = 2001;

/// One state as the bin prints it.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub name: String,
    pub nominal: String,
    pub unit: String,
}

/// The lines `name<TAB>nominal<TAB>unit` of `rotorcraft-fmu-states`.
pub fn parse_states(text: &str) -> Result<Vec<State>, String> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let mut f = l.split('\t');
            match (f.next(), f.next(), f.next()) {
                (Some(name), Some(nominal), unit) => Ok(State {
                    name: name.into(),
                    nominal: nominal.into(),
                    unit: unit.unwrap_or("").into(),
                }),
                _ => Err(format!("bad state line \"{l}\"")),
            }
        })
        .collect()
}

/// The FMI 2.0 description `xml` with the Model Exchange interface for `states`.
pub fn with_model_exchange(xml: &str, states: &[State], built_for: &str) -> Result<String, String> {
    let mut root = parse(xml)?;
    let cs = root
        .child("CoSimulation")
        .ok_or("no <CoSimulation>")?
        .clone();
    let mut me = Element::new("ModelExchange", &[]);
    for key in [
        "modelIdentifier",
        "needsExecutionTool",
        "canBeInstantiatedOnlyOncePerProcess",
        "canNotUseMemoryManagementFunctions",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "providesDirectionalDerivative",
    ] {
        if let Some(v) = cs.attr(key) {
            me.set(key, v.into());
        }
    }
    me.set("completedIntegratorStepNotNeeded", "false".into());
    let at = root
        .children
        .iter()
        .position(|c| c.name == "CoSimulation")
        .expect("found above");
    root.children.insert(at, me);

    let vars = root
        .child_mut("ModelVariables")
        .ok_or("no <ModelVariables>")?;
    let first = vars.children.len() + 1;
    let n = states.len();
    for (i, s) in states.iter().enumerate() {
        let mut sv = Element::new(
            "ScalarVariable",
            &[
                ("name", format!("state.{}", s.name)),
                ("valueReference", (STATE_VR0 + i as u32).to_string()),
                ("causality", "local".into()),
                ("variability", "continuous".into()),
                ("initial", "calculated".into()),
                (
                    "description",
                    format!(
                        "Continuous state {} of the model ({built_for}), SI units; in a \
                         Co-Simulation of another aircraft or N_V: that model's state of this \
                         name, or 0 if it has none",
                        s.name
                    ),
                ),
            ],
        );
        let mut real = Element::new("Real", &[("nominal", s.nominal.clone())]);
        if !s.unit.is_empty() {
            real.set("unit", s.unit.clone());
        }
        sv.children.push(real);
        vars.children.push(sv);
    }
    for (i, s) in states.iter().enumerate() {
        let mut sv = Element::new(
            "ScalarVariable",
            &[
                ("name", format!("der(state.{})", s.name)),
                ("valueReference", (DERIVATIVE_VR0 + i as u32).to_string()),
                ("causality", "local".into()),
                ("variability", "continuous".into()),
                ("initial", "calculated".into()),
                (
                    "description",
                    format!("Time derivative of state.{}, SI units per second", s.name),
                ),
            ],
        );
        sv.children.push(Element::new(
            "Real",
            &[("derivative", (first + i).to_string())],
        ));
        vars.children.push(sv);
    }
    let state_indices: Vec<String> = (first..first + n).map(|i| i.to_string()).collect();

    let ms = root
        .child_mut("ModelStructure")
        .ok_or("no <ModelStructure>")?;
    let outputs = ms.child_mut("Outputs").ok_or("no <Outputs>")?;
    for u in &mut outputs.children {
        let mut deps: Vec<String> = u
            .attr("dependencies")
            .unwrap_or("")
            .split_whitespace()
            .map(String::from)
            .collect();
        let mut kinds: Vec<String> = match u.attr("dependenciesKind") {
            Some(k) => k.split_whitespace().map(String::from).collect(),
            None => vec!["dependent".into(); deps.len()],
        };
        if u.attr("dependencies").is_none() {
            continue; // depends on everything already
        }
        deps.extend(state_indices.iter().cloned());
        kinds.extend(std::iter::repeat_n("dependent".to_string(), n));
        u.set("dependencies", deps.join(" "));
        u.set("dependenciesKind", kinds.join(" "));
    }
    let mut derivatives = Element::new("Derivatives", &[]);
    for i in 0..n {
        derivatives.children.push(Element::new(
            "Unknown",
            &[("index", (first + n + i).to_string())],
        ));
    }
    let at = ms
        .children
        .iter()
        .position(|c| c.name == "Outputs")
        .expect("found above");
    ms.children.insert(at + 1, derivatives);
    let initial = ms
        .child_mut("InitialUnknowns")
        .ok_or("no <InitialUnknowns>")?;
    for i in first..first + 2 * n {
        initial
            .children
            .push(Element::new("Unknown", &[("index", i.to_string())]));
    }

    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&format!(
        "<!-- Generated by `cargo xtask fmu` from modelDescription/modelDescription.xml and the \
         continuous states of {built_for} (rotorcraft-fmu-states). Do not edit. -->\n"
    ));
    root.write(0, &mut out);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn states() -> Vec<State> {
        parse_states("u\t10\tm/s\nmain.lambda0\t0.05\t\n").unwrap()
    }

    #[test]
    fn states_and_derivatives_are_declared_and_linked() {
        let xml = std::fs::read_to_string(
            crate::workspace_root().join(crate::packaging::MODEL_DESCRIPTION),
        )
        .unwrap();
        let out = with_model_exchange(&xml, &states(), "bo105, N_V = 10").unwrap();
        let root = parse(&out).unwrap();
        assert!(root.child("ModelExchange").is_some());
        let vars = &root.child("ModelVariables").unwrap().children;
        let n0 = vars.len() - 4;
        assert_eq!(vars[n0].attr("name"), Some("state.u"));
        assert_eq!(vars[n0].attr("valueReference"), Some("1001"));
        assert_eq!(vars[n0 + 2].attr("name"), Some("der(state.u)"));
        assert_eq!(
            vars[n0 + 2].children[0].attr("derivative"),
            Some((n0 + 1).to_string().as_str())
        );
        let ms = root.child("ModelStructure").unwrap();
        assert_eq!(ms.child("Derivatives").unwrap().children.len(), 2);
        // An output without inputs now depends on the states.
        let u_out = &ms.child("Outputs").unwrap().children[0];
        assert_eq!(
            u_out.attr("dependencies"),
            Some(format!("{} {}", n0 + 1, n0 + 2).as_str())
        );
        // And the FMI 3.0 translation keeps the links (value references).
        let xml3 = crate::fmi3_description::to_fmi3(&out).unwrap();
        assert!(xml3.contains("<ModelExchange"), "{xml3}");
        assert!(xml3.contains("derivative=\"1001\""));
        assert!(xml3.contains("<ContinuousStateDerivative valueReference=\"2001\""));
    }
}
