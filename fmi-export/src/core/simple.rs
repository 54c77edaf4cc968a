//! What the models with a plain variable table (parameters, inputs, outputs; the Turbulence and
//! Autopilot FMUs) share: the checks every set must pass, the start values of the table, the
//! byte format of a value in an FMU state, and their [`FmuModel`](super::model::FmuModel)
//! `info`, `get` and `set` over a [`Store`] ([`info`], [`Store::get_or_output`],
//! [`Store::set_checked`]).

use super::instance::{unknown_vr, wrong_type};
use super::model::{Context, Failure};
use super::serialize::{Reader, Writer};
use super::state_machine::Function;
use super::table::{Causality, Variability, VariableInfo, VariableType};
use super::value::Value;

/// The checks of a set of `value` into the variable `info` that do not depend on the model:
/// its type, an output or local variable (never set), a fixed parameter after initialization,
/// a non-finite Real. The message names the variable.
pub fn check_settable(ctx: &Context, info: &VariableInfo, value: &Value) -> Result<(), Failure> {
    if value.kind() != info.kind {
        return Err(wrong_type(
            ctx.version,
            info.value_reference,
            info.name,
            info.kind,
            value.kind(),
        ));
    }
    match info.causality {
        Causality::Parameter => {
            if ctx.running() && info.variability != Variability::Tunable {
                return Err(Failure::error(format!(
                    "`{}` is a fixed parameter: it can only be set before {}",
                    info.name,
                    ctx.fname(Function::ExitInitializationMode)
                )));
            }
        }
        Causality::Input => {}
        _ => {
            return Err(Failure::error(format!(
                "`{}` is an output: it cannot be set",
                info.name
            )))
        }
    }
    if let Value::Real(v) = value {
        if !v.is_finite() {
            let what = if info.causality == Causality::Input {
                "input "
            } else {
                ""
            };
            return Err(Failure::error(format!(
                "{what}`{}` must be finite, got {v}",
                info.name
            )));
        }
    }
    Ok(())
}

/// The variable of `vr` in `table`, or the error "unknown value reference".
pub fn lookup(table: &'static [VariableInfo], vr: u32) -> Result<&'static VariableInfo, Failure> {
    table
        .iter()
        .find(|v| v.value_reference == vr)
        .ok_or_else(|| unknown_vr(vr))
}

/// The name and type of the variable of `vr` in `table` (`FmuModel::info` of a table model).
pub fn info(table: &'static [VariableInfo], vr: u32) -> Option<(&'static str, VariableType)> {
    table
        .iter()
        .find(|v| v.value_reference == vr)
        .map(|v| (v.name, v.kind))
}

/// The start value of a variable of the table (the generator has checked that parameters and
/// inputs have one of their type).
pub fn start(info: &VariableInfo) -> Value {
    info.start
        .and_then(|s| Value::parse(info.kind, s))
        .unwrap_or_else(|| panic!("the generated table gives `{}` a start value", info.name))
}

/// A Real, or the error naming the variable.
pub fn real(info: &VariableInfo, value: &Value) -> Result<f64, Failure> {
    match value {
        Value::Real(v) => Ok(*v),
        _ => Err(Failure::error(format!("`{}` is not a Real", info.name))),
    }
}

/// Write a value by its type.
pub fn write_value(w: &mut Writer, value: &Value) {
    match value {
        Value::Real(v) => w.f64(*v),
        Value::Integer(v) => w.i32(*v),
        Value::Boolean(v) => w.u8(u8::from(*v)),
        Value::String(v) => w.bytes(v.as_bytes()),
    }
}

/// Read a value of `kind` written by [`write_value`] (`what` names it in errors).
pub fn read_value(r: &mut Reader<'_>, kind: VariableType, what: &str) -> Result<Value, String> {
    Ok(match kind {
        VariableType::Real => Value::Real(r.f64(what)?),
        VariableType::Integer => Value::Integer(r.i32(what)?),
        VariableType::Boolean => Value::Boolean(r.bool(what)?),
        VariableType::String => Value::String(r.string(what)?),
    })
}

/// The values of the parameters and inputs of a generated table, by table index (outputs have
/// none: the model computes them).
#[derive(Debug, Clone, PartialEq)]
pub struct Store {
    table: &'static [VariableInfo],
    values: Vec<Option<Value>>,
}

/// True for the variables a [`Store`] keeps.
fn stored(info: &VariableInfo) -> bool {
    matches!(info.causality, Causality::Parameter | Causality::Input)
}

impl Store {
    /// The start values of `table`.
    pub fn new(table: &'static [VariableInfo]) -> Store {
        Store {
            table,
            values: table.iter().map(|v| stored(v).then(|| start(v))).collect(),
        }
    }

    /// The value of the variable at `index` of the table.
    pub fn get(&self, index: usize) -> &Value {
        self.values[index]
            .as_ref()
            .unwrap_or_else(|| panic!("`{}` is not stored", self.table[index].name))
    }

    /// The Real at `index` (the table's type).
    pub fn real(&self, index: usize) -> f64 {
        match self.get(index) {
            Value::Real(v) => *v,
            other => panic!("`{}` is {other:?}, not Real", self.table[index].name),
        }
    }

    /// The Boolean at `index`.
    pub fn boolean(&self, index: usize) -> bool {
        match self.get(index) {
            Value::Boolean(v) => *v,
            other => panic!("`{}` is {other:?}, not Boolean", self.table[index].name),
        }
    }

    /// The Integer at `index`.
    pub fn integer(&self, index: usize) -> i32 {
        match self.get(index) {
            Value::Integer(v) => *v,
            other => panic!("`{}` is {other:?}, not Integer", self.table[index].name),
        }
    }

    /// The table index and the variable of `vr`, or the error "unknown value reference".
    fn find(&self, vr: u32) -> Result<(usize, &'static VariableInfo), Failure> {
        self.table
            .iter()
            .enumerate()
            .find(|(_, v)| v.value_reference == vr)
            .ok_or_else(|| unknown_vr(vr))
    }

    /// `FmuModel::get` of a table model: the stored value of a parameter or input, or for an
    /// output `output(vr)` (a Real), an error naming it if that is not finite (never a silent
    /// NaN).
    pub fn get_or_output(
        &self,
        vr: u32,
        output: impl FnOnce(u32) -> f64,
    ) -> Result<Value, Failure> {
        let (index, info) = self.find(vr)?;
        if stored(info) {
            return Ok(self.get(index).clone());
        }
        let v = output(vr);
        if !v.is_finite() {
            return Err(Failure::error(format!(
                "output `{}` is not finite ({v})",
                info.name
            )));
        }
        Ok(Value::Real(v))
    }

    /// `FmuModel::set` of a table model: the variable of `vr` set to `value` after
    /// [`check_settable`] and the model's range check `check_range` (which names the variable
    /// and the limit); an error leaves the store as it was.
    pub fn set_checked(
        &mut self,
        ctx: &Context,
        vr: u32,
        value: Value,
        check_range: impl Fn(&VariableInfo, &Value) -> Result<(), String>,
    ) -> Result<(), Failure> {
        let (index, info) = self.find(vr)?;
        check_settable(ctx, info, &value)?;
        check_range(info, &value).map_err(Failure::error)?;
        self.set(index, value);
        Ok(())
    }

    /// Set the variable at `index` (checked by the caller).
    pub fn set(&mut self, index: usize, value: Value) {
        assert_eq!(value.kind(), self.table[index].kind, "type checked");
        self.values[index] = Some(value);
    }

    /// The bytes of every stored value, in table order.
    pub fn write(&self, w: &mut Writer) {
        for v in self.values.iter().flatten() {
            write_value(w, v);
        }
    }

    /// The values of `table` from the bytes of [`Store::write`], each through `check` (the
    /// model's range checks, as its setters make them).
    pub fn read(
        table: &'static [VariableInfo],
        r: &mut Reader<'_>,
        check: impl Fn(&VariableInfo, &Value) -> Result<(), String>,
    ) -> Result<Store, String> {
        let mut s = Store::new(table);
        for (i, info) in table.iter().enumerate() {
            if stored(info) {
                let v = read_value(r, info.kind, info.name)?;
                check(info, &v)?;
                s.values[i] = Some(v);
            }
        }
        Ok(s)
    }
}
