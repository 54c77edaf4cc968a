//! The checker against the example's description and one broken copy per rule: each problem is
//! an error naming the variable or element; the generators' output for the example.

use super::*;

const EXAMPLE: &str = include_str!("../../../examples/mass-spring-damper/modelDescription.xml");

/// The example with `from` replaced by `to` (which must occur).
fn broken(from: &str, to: &str) -> String {
    assert!(EXAMPLE.contains(from), "{from}");
    EXAMPLE.replacen(from, to, 1)
}

/// The first problem `check` finds in `xml` (parse errors included).
fn problem(xml: &str) -> String {
    parse(xml)
        .and_then(|md| check(&md))
        .expect_err("the check must fail")
}

#[test]
fn the_example_passes() {
    let md = parse(EXAMPLE).unwrap();
    check(&md).unwrap();
    require_display_units(&md, &[]).unwrap();
    assert_eq!(md.model_identifier, "MassSpringDamper");
    assert_eq!(md.variables.len(), 8);
    assert_eq!(md.outputs, [7, 8]);
}

#[test]
fn each_broken_rule_is_an_error_naming_it() {
    let cases = [
        (
            broken(
                r#"name="k" valueReference="2""#,
                r#"name="k" valueReference="1""#,
            ),
            "duplicate valueReference 1 (variables `m` and `k`)",
        ),
        (
            broken(r#"name="c""#, r#"name="m""#),
            "duplicate variable name `m`",
        ),
        (
            broken(r#"<Unknown index="8" dependencies=""/>"#, ""),
            "output `v` (index 8) is missing from <ModelStructure><Outputs>",
        ),
        (
            broken(r#"<Unknown index="7"/>"#, ""),
            "output `x` (index 7) is missing from <ModelStructure><InitialUnknowns>",
        ),
        (
            broken(
                r#"causality="parameter" variability="tunable""#,
                r#"causality="parameter" variability="continuous""#,
            ),
            "variable `k`: causality parameter with variability continuous is not legal",
        ),
        (
            broken(r#"<Real unit="N" start="0"/>"#, r#"<Real unit="N"/>"#),
            "input `F` has no start value",
        ),
        (
            broken(r#"<Real unit="m"/>"#, r#"<Real unit="m" start="0"/>"#),
            "variable `x` is initial=calculated and must not have a start value",
        ),
        (
            broken(
                r#"<Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>"#,
                "",
            ),
            "variable `F`: unit N is not in <UnitDefinitions>",
        ),
        (
            broken(
                r#"<Real unit="kg" start="1"/>"#,
                r#"<Real unit="kg" displayUnit="g" start="1"/>"#,
            ),
            "variable `m`: displayUnit g is not a display unit of kg",
        ),
        (
            broken(
                r#"<Category name="logAll""#,
                r#"<Category name="logEverything""#,
            ),
            "<LogCategories> lacks the category logAll",
        ),
        (
            broken(
                r#"<DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>"#,
                "",
            ),
            "<DefaultExperiment> is missing",
        ),
        (
            broken(r#"fmiVersion="2.0""#, r#"fmiVersion="3.0""#),
            "fmiVersion is \"3.0\", expected \"2.0\"",
        ),
        (
            broken("</ModelVariables>", "</ModelVariable>"),
            "not well formed",
        ),
    ];
    for (xml, expected) in &cases {
        let p = problem(xml);
        assert!(p.contains(expected), "expected `{expected}`, got `{p}`");
    }
}

#[test]
fn a_display_unit_rule_names_the_variable_without_it() {
    let md = parse(EXAMPLE).unwrap();
    let e = require_display_units(&md, DEG_KT_FT).unwrap_err();
    assert_eq!(e, "variable `x0` (unit m) needs displayUnit=\"ft\"");
    // A rule for a unit the description does not use passes.
    require_display_units(&md, &[("rad", "deg")]).unwrap();
}

#[test]
fn the_table_and_the_enum_of_the_example() {
    let md = parse(EXAMPLE).unwrap();
    let table = generate_table(&md, "fmi_export::core::table", "modelDescription.xml");
    assert!(table.contains(r#"pub const GUID: &str = "{8e6ba912-4f28-4f84-9e72-86ffbbbca39f}";"#));
    assert!(table.contains("pub const VR_X0: u32 = 4;"));
    assert!(table.contains("pub use fmi_export::core::table::{"));
    let e = generate_enum(&md).unwrap();
    assert!(e.contains("    X0 = 3,"), "{e}");
    assert!(e.contains("            201 => Some(Var::X),"), "{e}");
    // Two names with the same variant are an error naming both.
    let md = parse(&broken(r#"name="v0""#, r#"name="x_0""#)).unwrap();
    check(&md).unwrap();
    let e = generate_enum(&md).unwrap_err();
    assert_eq!(e, "variables `x0` and `x_0` both map to the variant X0");
    assert_eq!(variant_name("d_theta1s"), "DTheta1s");
    assert_eq!(const_name("wind_N"), "VR_WIND_N");
}
