//! A value of one of the four FMI base types, as the getters and setters pass it between the
//! core and a model.

use super::table::VariableType;

/// A value of one of the four FMI base types.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// fmi2Real / fmi3Float64.
    Real(f64),
    /// fmi2Integer / fmi3Int32.
    Integer(i32),
    /// fmi2Boolean / fmi3Boolean.
    Boolean(bool),
    /// fmi2String / fmi3String.
    String(String),
}

impl Value {
    /// The FMI type of the value.
    pub fn kind(&self) -> VariableType {
        match self {
            Value::Real(_) => VariableType::Real,
            Value::Integer(_) => VariableType::Integer,
            Value::Boolean(_) => VariableType::Boolean,
            Value::String(_) => VariableType::String,
        }
    }

    /// The value of a `start` attribute of type `kind` (`None`: not a value of that type).
    pub fn parse(kind: VariableType, text: &str) -> Option<Value> {
        match kind {
            VariableType::Real => text.trim().parse().ok().map(Value::Real),
            VariableType::Integer => text.trim().parse().ok().map(Value::Integer),
            VariableType::Boolean => match text.trim() {
                "true" | "1" => Some(Value::Boolean(true)),
                "false" | "0" => Some(Value::Boolean(false)),
                _ => None,
            },
            VariableType::String => Some(Value::String(text.to_string())),
        }
    }
}
