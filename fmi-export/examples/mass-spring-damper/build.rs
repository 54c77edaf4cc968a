//! Checks `modelDescription.xml` and generates the variable table `$OUT_DIR/variables.rs` from
//! it (no display-unit rules: `&[]`). A variable the model does not serve fails to compile:
//! the model matches on the generated enum `Var` without a wildcard arm.

fn main() {
    fmi_export_build::model_description::generate_for_fmu("modelDescription.xml", &[]);
}
