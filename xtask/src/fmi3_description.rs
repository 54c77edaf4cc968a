//! The FMI 3.0 descriptions of this workspace's FMUs, generated from their FMI 2.0 ones by the
//! exporter (`fmi_export_build::package::fmi3`); the tests check the rotorcraft's and the
//! closed-loop FMUs' translations.

pub use fmi_export_build::package::fmi3::{parse, Element};

use crate::packaging::MODEL_DESCRIPTION;

/// The FMI 3.0 model description of the rotorcraft's FMI 2.0 one `xml2`.
pub fn to_fmi3(xml2: &str) -> Result<String, String> {
    to_fmi3_of(xml2, MODEL_DESCRIPTION)
}

/// The FMI 3.0 model description of the FMI 2.0 one `xml2`, read from `source` (a path in the
/// workspace, named in the generated file's header comment): the rotorcraft's or a
/// closed-loop FMU's (`modelDescription/<Id>.xml`).
pub fn to_fmi3_of(xml2: &str, source: &str) -> Result<String, String> {
    fmi_export_build::package::fmi3::to_fmi3(xml2, source)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fmi2() -> String {
        std::fs::read_to_string(crate::workspace_root().join(MODEL_DESCRIPTION)).unwrap()
    }

    #[test]
    fn every_variable_keeps_its_value_reference_and_type() {
        let xml2 = fmi2();
        let xml3 = to_fmi3(&xml2).unwrap();
        let d2 = parse(&xml2).unwrap();
        let d3 = parse(&xml3).unwrap();
        let v2 = &d2.child("ModelVariables").unwrap().children;
        let v3 = &d3.child("ModelVariables").unwrap().children;
        assert_eq!(v3.len(), v2.len() + 1, "time is added");
        assert_eq!(v3[0].attr("name"), Some("time"));
        assert_eq!(v3[0].attr("causality"), Some("independent"));
        for (a, b) in v2.iter().zip(&v3[1..]) {
            for key in [
                "name",
                "valueReference",
                "causality",
                "variability",
                "description",
            ] {
                assert_eq!(a.attr(key), b.attr(key), "{key} of {:?}", a.attr("name"));
            }
            let ty = &a.children[0];
            let fmi3_type = match ty.name.as_str() {
                "Real" => "Float64",
                "Integer" => "Int32",
                other => other,
            };
            assert_eq!(fmi3_type, b.name);
            let start3 = match b.child("Start") {
                Some(s) => s.attr("value"),
                None => b.attr("start"),
            };
            assert_eq!(ty.attr("start"), start3, "start of {:?}", a.attr("name"));
        }
        assert_eq!(
            d3.attr("instantiationToken"),
            d2.attr("guid"),
            "the token is the GUID"
        );
    }

    #[test]
    fn the_model_structure_names_value_references() {
        let xml3 = to_fmi3(&fmi2()).unwrap();
        let d3 = parse(&xml3).unwrap();
        let ms = d3.child("ModelStructure").unwrap();
        let outputs: Vec<&Element> = ms.children.iter().filter(|c| c.name == "Output").collect();
        let n_outputs = d3
            .child("ModelVariables")
            .unwrap()
            .children
            .iter()
            .filter(|v| v.attr("causality") == Some("output"))
            .count();
        assert_eq!(outputs.len(), n_outputs);
        let q = outputs
            .iter()
            .find(|o| o.attr("valueReference") == Some("205"))
            .expect("q (205) is an output");
        assert!(q.attr("valueReference").is_some());
        let cs = d3.child("CoSimulation").unwrap();
        assert_eq!(cs.attr("modelIdentifier"), Some("Rotorcraft3"));
        assert_eq!(cs.attr("canGetAndSetFMUState"), Some("true"));
        assert_eq!(cs.attr("needsExecutionTool"), Some("false"));
    }

    #[test]
    fn the_closed_loop_fmus_keep_every_variable_and_get_their_fmi3_identifier() {
        for (source, id) in [
            ("modelDescription/Turbulence.xml", "Turbulence3"),
            ("modelDescription/Autopilot.xml", "Autopilot3"),
        ] {
            let xml2 = std::fs::read_to_string(crate::workspace_root().join(source)).unwrap();
            let xml3 = to_fmi3_of(&xml2, source).unwrap();
            assert!(
                xml3.contains(&format!("from {source} (FMI 2.0")),
                "{source}"
            );
            let d2 = parse(&xml2).unwrap();
            let d3 = parse(&xml3).unwrap();
            let v2 = &d2.child("ModelVariables").unwrap().children;
            let v3 = &d3.child("ModelVariables").unwrap().children;
            assert_eq!(v3.len(), v2.len() + 1, "{source}: time is added");
            for (a, b) in v2.iter().zip(&v3[1..]) {
                for key in ["name", "valueReference", "causality", "variability"] {
                    assert_eq!(a.attr(key), b.attr(key), "{source}: {key}");
                }
            }
            let cs = d3.child("CoSimulation").unwrap();
            assert_eq!(cs.attr("modelIdentifier"), Some(id));
            assert!(d3.child("ModelExchange").is_none(), "{source}: CS only");
            assert_eq!(d3.attr("instantiationToken"), d2.attr("guid"));
        }
    }
}
