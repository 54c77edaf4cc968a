//! The FMU interface contract (DESIGN.md section 6), checked through the variable table that
//! build.rs generates from modelDescription/modelDescription.xml.

use std::collections::HashSet;

use rotorcraft::fmi::rotorcraft::variables::{
    by_name, by_value_reference, Causality, Variability, VariableInfo, VariableType, GUID,
    MODEL_IDENTIFIER, VARIABLES, VR_D_THETA0, VR_N_V, VR_TRIM_CONVERGED, VR_V_T,
};

use Causality::{Input, Output, Parameter};
use VariableType::{Boolean, Integer, Real, String as Str};

/// Every name DESIGN.md section 6 requires, with its type and causality.
const REQUIRED: &[(&str, VariableType, Causality)] = &[
    // parameters
    ("aircraft", Str, Parameter),
    ("N_V", Integer, Parameter),
    ("trim", Boolean, Parameter),
    ("V_trim", Real, Parameter),
    ("h_trim", Real, Parameter),
    ("gamma_trim", Real, Parameter),
    ("turn_rate_trim", Real, Parameter),
    ("beta_trim", Real, Parameter),
    ("step_size_internal", Real, Parameter),
    // inputs
    ("d_theta0", Real, Input),
    ("d_theta1s", Real, Input),
    ("d_theta1c", Real, Input),
    ("d_theta0tr", Real, Input),
    ("wind_N", Real, Input),
    ("wind_E", Real, Input),
    ("wind_D", Real, Input),
    // outputs
    ("u", Real, Output),
    ("v", Real, Output),
    ("w", Real, Output),
    ("p", Real, Output),
    ("q", Real, Output),
    ("r", Real, Output),
    ("phi", Real, Output),
    ("theta", Real, Output),
    ("psi", Real, Output),
    ("x_N", Real, Output),
    ("y_E", Real, Output),
    ("h", Real, Output),
    ("V_T", Real, Output),
    ("alpha", Real, Output),
    ("beta", Real, Output),
    ("gamma", Real, Output),
    ("a_x", Real, Output),
    ("a_y", Real, Output),
    ("a_z", Real, Output),
    ("beta0", Real, Output),
    ("beta1c", Real, Output),
    ("beta1s", Real, Output),
    ("lambda0", Real, Output),
    ("theta0", Real, Output),
    ("theta1s", Real, Output),
    ("theta1c", Real, Output),
    ("theta0tr", Real, Output),
    ("thrust", Real, Output),
    ("power", Real, Output),
    ("F_hub_x", Real, Output),
    ("F_hub_y", Real, Output),
    ("F_hub_z", Real, Output),
    ("M_hub_x", Real, Output),
    ("M_hub_y", Real, Output),
    ("M_hub_z", Real, Output),
    ("trim_converged", Boolean, Output),
    ("trim_residual", Real, Output),
];

fn var(name: &str) -> &'static VariableInfo {
    by_name(name).unwrap_or_else(|| panic!("variable `{name}` missing from modelDescription.xml"))
}

#[test]
fn every_required_variable_is_present_with_its_type_and_causality() {
    for &(name, kind, causality) in REQUIRED {
        let v = var(name);
        assert_eq!(v.kind, kind, "type of `{name}`");
        assert_eq!(v.causality, causality, "causality of `{name}`");
        assert!(
            !v.description.is_empty(),
            "`{name}` needs a description (units, frame, sign)"
        );
    }
}

#[test]
fn parameters_have_the_documented_variability_and_start() {
    let n_v = var("N_V");
    assert_eq!(n_v.kind, Integer);
    assert_eq!(n_v.variability, Variability::Tunable);
    assert_eq!(n_v.start, Some("10"));

    let aircraft = var("aircraft");
    assert_eq!(aircraft.variability, Variability::Fixed);
    assert_eq!(aircraft.start, Some("bo105"));

    // A built-in aircraft without a String: 0 (custom) lets `aircraft` decide.
    let aircraft_type = var("aircraft_type");
    assert_eq!(aircraft_type.kind, Integer);
    assert_eq!(aircraft_type.variability, Variability::Fixed);
    assert_eq!(aircraft_type.start, Some("0"));

    let trim = var("trim");
    assert_eq!(trim.variability, Variability::Fixed);
    assert_eq!(trim.start, Some("true"));

    for name in [
        "V_trim",
        "h_trim",
        "gamma_trim",
        "turn_rate_trim",
        "beta_trim",
        "step_size_internal",
    ] {
        let v = var(name);
        assert_eq!(v.variability, Variability::Fixed, "variability of `{name}`");
        let start: f64 = v
            .start
            .unwrap_or_else(|| panic!("`{name}` has no start"))
            .parse()
            .unwrap_or_else(|e| panic!("start of `{name}`: {e}"));
        assert!(start.is_finite(), "start of `{name}`");
    }
    let v_trim: f64 = var("V_trim").start.unwrap().parse().unwrap();
    assert!(
        (v_trim - 60.0 * 1852.0 / 3600.0).abs() < 1e-3,
        "V_trim starts at 60 kt"
    );
    let dt: f64 = var("step_size_internal").start.unwrap().parse().unwrap();
    assert_eq!(dt, 0.0, "step_size_internal starts at 0 = automatic");
}

#[test]
fn inputs_are_continuous_and_start_at_zero() {
    let inputs: Vec<_> = VARIABLES.iter().filter(|v| v.causality == Input).collect();
    assert_eq!(
        inputs.len(),
        8,
        "exactly the four control increments, the three wind components and the nacelle command"
    );
    for v in inputs {
        assert_eq!(v.kind, Real, "type of `{}`", v.name);
        assert_eq!(
            v.variability,
            Variability::Continuous,
            "variability of `{}`",
            v.name
        );
        let start: f64 = v.start.expect("inputs need a start").parse().unwrap();
        assert_eq!(start, 0.0, "start of `{}`", v.name);
    }
}

#[test]
fn outputs_have_no_start_and_trim_outputs_are_discrete() {
    for v in VARIABLES.iter().filter(|v| v.causality == Output) {
        assert_eq!(
            v.start, None,
            "output `{}` is initial=calculated: no start",
            v.name
        );
    }
    assert_eq!(var("trim_converged").variability, Variability::Discrete);
    assert_eq!(var("trim_residual").variability, Variability::Discrete);
    assert_eq!(var("a_z").variability, Variability::Continuous);
}

#[test]
fn names_and_value_references_are_unique() {
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in VARIABLES {
        assert!(names.insert(v.name), "duplicate name `{}`", v.name);
        assert!(
            vrs.insert(v.value_reference),
            "duplicate value reference {} (`{}`)",
            v.value_reference,
            v.name
        );
        assert_eq!(
            by_value_reference(v.value_reference).map(|w| w.name),
            Some(v.name)
        );
    }
}

#[test]
fn generated_constants_match_the_table() {
    assert_eq!(VR_N_V, var("N_V").value_reference);
    assert_eq!(VR_D_THETA0, var("d_theta0").value_reference);
    assert_eq!(VR_V_T, var("V_T").value_reference);
    assert_eq!(VR_TRIM_CONVERGED, var("trim_converged").value_reference);
    assert_eq!(MODEL_IDENTIFIER, "Rotorcraft");
}

#[test]
fn guid_matches_the_xml_file() {
    assert!(!GUID.trim().is_empty(), "GUID must not be empty");
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    let xml = std::fs::read_to_string(path).expect("read modelDescription.xml");
    let key = "guid=\"";
    let start = xml.find(key).expect("guid attribute in the XML") + key.len();
    let len = xml[start..].find('"').expect("closing quote of guid");
    assert_eq!(GUID, &xml[start..start + len]);
}

#[test]
fn every_value_reference_is_served_by_the_variant_of_the_same_name() {
    use rotorcraft::fmi::rotorcraft::variables::{variable, Variable};
    use rotorcraft::physics::output_names::Output as Out;
    for v in VARIABLES {
        let served = variable(v.value_reference)
            .unwrap_or_else(|| panic!("`{}` has no Rust variant", v.name));
        let name = match served {
            Variable::Parameter(p) => p.name(),
            Variable::Input(i) => i.name(),
            Variable::Output(o) => o.name(),
            Variable::Trim(t) => t.name(),
            Variable::Kinematic(k) => k.name(),
        };
        assert_eq!(name, v.name);
        assert_eq!(served.value_reference(), v.value_reference);
        assert_eq!(served.info(), v);
    }
    assert_eq!(variable(0), None);
    assert_eq!(variable(9999), None);
    // Every continuous output of the model is an FMU variable.
    for &o in Out::ALL {
        assert_eq!(
            by_name(o.name()).map(|v| v.value_reference),
            Some(Variable::Output(o).value_reference())
        );
    }
}

#[test]
fn log_categories_include_the_required_ones() {
    use rotorcraft::fmi::rotorcraft::variables::LOG_CATEGORIES;
    let names: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
    for required in ["logStatusWarning", "logStatusError", "logAll", "logTrim"] {
        assert!(names.contains(&required), "{required} missing: {names:?}");
    }
    assert!(LOG_CATEGORIES.iter().all(|c| !c.1.is_empty()));
}

#[test]
fn the_value_references_of_time_and_the_generated_states_are_free() {
    use rotorcraft::fmi::rotorcraft::model_exchange::{DERIVATIVE_VR0, STATE_VR0};
    use rotorcraft::fmi::rotorcraft::names::TIME_VALUE_REFERENCE;
    for v in VARIABLES {
        assert_ne!(v.value_reference, TIME_VALUE_REFERENCE, "{}", v.name);
        assert!(
            v.value_reference < STATE_VR0,
            "{}: reserved for the states",
            v.name
        );
    }
    const { assert!(DERIVATIVE_VR0 >= STATE_VR0 + 1000, "room for 1000 states") };
}

/// The packaged descriptions (built by the test itself, see support/packaged.rs): the Model
/// Exchange states are the model's own, for the aircraft and N_V recorded in the FMU.
#[path = "support/packaged.rs"]
mod packaged;

#[test]
fn the_packaged_model_exchange_states_are_the_models() {
    use rotorcraft::fmi::rotorcraft::model_exchange::read_layout;
    let fmu = packaged::unpacked().expect("the packaged FMUs");
    for (dir, state_tag) in [
        ("unpacked", "<ScalarVariable name=\"state."),
        ("unpacked3", "<Float64 name=\"state."),
    ] {
        let layout = read_layout(&fmu.join(dir).join("resources")).unwrap();
        let model = rotorcraft::Model::load(&layout.aircraft, layout.n_v).unwrap();
        let names: Vec<String> = layout.states.iter().map(|s| s.name.clone()).collect();
        assert_eq!(
            names,
            model.state_names(),
            "{dir}: the state list is the model's"
        );
        let xml = std::fs::read_to_string(fmu.join(dir).join("modelDescription.xml")).unwrap();
        let declared: Vec<String> = xml
            .split(state_tag)
            .skip(1)
            .map(|s| s.split('"').next().unwrap().to_string())
            .collect();
        assert_eq!(
            declared, names,
            "{dir}: the description declares the state list"
        );
        let derivatives = xml.matches("name=\"der(state.").count();
        assert_eq!(derivatives, names.len(), "{dir}");
    }
}
