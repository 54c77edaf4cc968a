//! The types of a generated variable table: every FMU's `build.rs` turns its modelDescription
//! into a `VARIABLES: &[VariableInfo]` of these (with `fmi-export-build`, see the crate docs).

/// FMI 2.0 base type of a variable.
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

/// One `<ScalarVariable>` of a model description.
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
