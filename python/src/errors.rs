//! The package's exception, `rotorcraft.RotorcraftError` (a `ValueError`), and the guard that
//! runs the model: a Rust error becomes the exception with the CLI's one-line message, a Rust
//! panic becomes the exception too (nothing unwinds into Python).

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};

pyo3::create_exception!(
    rotorcraft,
    RotorcraftError,
    PyValueError,
    "Bad input or a model failure: the one-line message the `rotorcraft` CLI prints (the \
     argument and its limit), a trim that does not converge, or an internal error."
);

/// The exception of a message: its lines joined into one, as the CLI prints it.
pub fn error(msg: impl AsRef<str>) -> PyErr {
    let line: Vec<&str> = msg.as_ref().lines().map(str::trim).collect();
    RotorcraftError::new_err(line.join("; "))
}

/// The text of a panic payload.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".into())
}

/// Run `f` without the GIL (other Python threads run meanwhile): its error or its panic
/// becomes a [`RotorcraftError`].
pub fn released<T: Send>(
    py: Python<'_>,
    f: impl FnOnce() -> Result<T, String> + Send,
) -> PyResult<T> {
    py.detach(|| catch_unwind(AssertUnwindSafe(f)))
        .map_err(|p| {
            error(format!(
                "internal error (a Rust panic): {}",
                panic_text(p.as_ref())
            ))
        })?
        .map_err(error)
}

/// Run `f` holding the GIL (it calls Python), its panic caught as in [`released`].
pub fn guarded<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|p| {
        error(format!(
            "internal error (a Rust panic): {}",
            panic_text(p.as_ref())
        ))
    })?
}

/// `_rotorcraft._panic(message)`: panics inside the guard, so that the tests see a panic
/// arrive as a `RotorcraftError`.
#[pyfunction]
pub fn _panic(py: Python<'_>, message: String) -> PyResult<()> {
    released(py, move || -> Result<(), String> { panic!("{message}") })
}
