//! Build script: turns `modelDescription/Autopilot.xml`, the one source of truth for the Autopilot FMU's
//! interface, into `$OUT_DIR/variables.rs` (GUID, model identifier, log categories, one
//! `VR_<NAME>` constant per variable, the `VARIABLES` table and the enum `Var` of its
//! variables), after the exporter's checks (`fmi_export_build::model_description`) and the
//! workspace's display units (deg, kt, ft). The model matches on `Var` without a wildcard arm,
//! so a variable added to the XML does not compile until the model serves it.

const MODEL_DESCRIPTION: &str = "../../modelDescription/Autopilot.xml";

fn main() {
    fmi_export_build::model_description::generate_for_fmu(
        MODEL_DESCRIPTION,
        fmi_export_build::model_description::DEG_KT_FT,
    );
}
