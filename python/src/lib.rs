//! The Python extension module `rotorcraft._rotorcraft` (re-exported by the package
//! `rotorcraft`, python/rotorcraft/__init__.py): the Rust model's trim, linearization, envelope
//! sweep and simulation with numpy arrays. Units at this edge: speeds in kt, altitude in m,
//! angles in deg (`*_deg`), rates in deg/s; arrays and outputs SI (rad, m/s, N, W).
//!
//! Every call runs the model without the GIL and inside a panic guard: bad input and model
//! failures raise `rotorcraft.RotorcraftError` (a `ValueError`) with the CLI's one-line
//! message; a Rust panic raises it too.

use pyo3::prelude::*;

mod aircraft;
mod case;
mod convert;
mod errors;
mod linear;
mod simulate;
mod sweep;
mod trim;

#[pymodule]
fn _rotorcraft(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add(
        "RotorcraftError",
        m.py().get_type::<errors::RotorcraftError>(),
    )?;
    m.add_class::<aircraft::Aircraft>()?;
    m.add_class::<trim::Trim>()?;
    m.add_class::<linear::Linear>()?;
    m.add_class::<sweep::Sweep>()?;
    m.add_class::<simulate::Simulation>()?;
    m.add_function(wrap_pyfunction!(trim::trim, m)?)?;
    m.add_function(wrap_pyfunction!(linear::linearize, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(errors::_panic, m)?)?;
    m.add(
        "OUTPUTS",
        rotorcraft::physics::output_names::Output::ALL
            .iter()
            .map(|o| o.name())
            .collect::<Vec<_>>(),
    )?;
    Ok(())
}
