//! `rotorcraft.Aircraft`: an aircraft configuration (built-in or a TOML file), its data
//! readable from Python (SI units, as in the file).

use crate::errors::error;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rotorcraft::physics::config::{self, AircraftConfig, Rotation};

/// An aircraft: `Aircraft.builtin("bo105")` or `Aircraft.from_file("my.toml")`.
#[pyclass(frozen, module = "rotorcraft")]
pub struct Aircraft {
    /// What it was loaded from: the built-in's name or the path as given (the CLI's
    /// `--aircraft`, and the `aircraft` of a trim's `to_dict()`).
    pub source: String,
    pub config: AircraftConfig,
}

impl Aircraft {
    /// A built-in name or a file path, as the CLI's `--aircraft` takes it.
    pub fn load(name_or_path: &str) -> PyResult<Aircraft> {
        let config = config::load_aircraft(name_or_path).map_err(|e| error(e.to_string()))?;
        Ok(Aircraft {
            source: name_or_path.to_string(),
            config,
        })
    }
}

/// `aircraft`: an `Aircraft`, or a built-in name or file path (str).
pub fn extract(aircraft: &Bound<'_, PyAny>) -> PyResult<Py<Aircraft>> {
    if let Ok(a) = aircraft.cast::<Aircraft>() {
        return Ok(a.clone().unbind());
    }
    match aircraft.extract::<String>() {
        Ok(name) => Py::new(aircraft.py(), Aircraft::load(&name)?),
        Err(_) => Err(error(format!(
            "aircraft must be a rotorcraft.Aircraft or a built-in name or file path, got {}",
            aircraft.get_type().name()?
        ))),
    }
}

#[pymethods]
impl Aircraft {
    /// A built-in aircraft by name (case-insensitive): see `Aircraft.builtins()`.
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Aircraft> {
        if config::builtin(name).is_none() {
            return Err(error(format!(
                "{name}: unknown aircraft: not a built-in ({})",
                config::BUILTIN_AIRCRAFT.join(", ")
            )));
        }
        Aircraft::load(name)
    }

    /// An aircraft from a TOML file (errors name the file, the key and the problem).
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<Aircraft> {
        let p = path.to_string_lossy().into_owned();
        if !path.is_file() {
            return Err(error(format!("{p}: no such file")));
        }
        Aircraft::load(&p)
    }

    /// The names of the built-in aircraft.
    #[staticmethod]
    fn builtins() -> Vec<&'static str> {
        config::BUILTIN_AIRCRAFT.to_vec()
    }

    /// Short identifier, e.g. "bo105".
    #[getter]
    fn name(&self) -> &str {
        &self.config.name
    }

    /// What it was loaded from (the built-in's name or the path).
    #[getter]
    fn source(&self) -> &str {
        &self.source
    }

    #[getter]
    fn description(&self) -> &str {
        &self.config.description
    }

    /// The largest true airspeed a trim accepts, kt.
    #[getter]
    fn max_speed_kt(&self) -> f64 {
        self.config.max_airspeed() / rotorcraft::analysis::condition::KNOT
    }

    /// Tilting nacelles (a tiltrotor): `nacelle_deg` applies.
    #[getter]
    fn has_nacelles(&self) -> bool {
        self.config.main_rotor.iter().any(|r| r.nacelle.is_some())
    }

    /// `{"mass": kg, "ixx", "iyy", "izz", "ixz": kg m^2}`.
    #[getter]
    fn mass<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.config.mass;
        let d = PyDict::new(py);
        d.set_item("mass", m.mass)?;
        d.set_item("ixx", m.ixx)?;
        d.set_item("iyy", m.iyy)?;
        d.set_item("izz", m.izz)?;
        d.set_item("ixz", m.ixz)?;
        Ok(d)
    }

    /// The main rotors, one dict each: name, blades (N), radius m, omega rad/s, chord m,
    /// twist rad, lift_slope 1/rad, flap_inertia kg m^2, hinge_offset m, flap_spring N m/rad,
    /// position m (body axes, x forward, y right, z down), rotation, shaft tilts rad,
    /// nacelle (bool).
    #[getter]
    fn rotors<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.config
            .main_rotor
            .iter()
            .map(|r| {
                let d = PyDict::new(py);
                d.set_item("name", &r.name)?;
                d.set_item("blades", r.blades)?;
                d.set_item("radius", r.radius)?;
                d.set_item("omega", r.omega)?;
                d.set_item("chord", r.chord)?;
                d.set_item("twist", r.twist)?;
                d.set_item("lift_slope", r.lift_slope)?;
                d.set_item("flap_inertia", r.flap_inertia)?;
                d.set_item("hinge_offset", r.hinge_offset)?;
                d.set_item("flap_spring", r.flap_spring)?;
                d.set_item("position", r.position.to_vec())?;
                d.set_item(
                    "rotation",
                    match r.rotation {
                        Rotation::Counterclockwise => "counterclockwise",
                        Rotation::Clockwise => "clockwise",
                    },
                )?;
                d.set_item("shaft_tilt_forward", r.shaft_tilt_forward)?;
                d.set_item("shaft_tilt_lateral", r.shaft_tilt_lateral)?;
                d.set_item("nacelle", r.nacelle.is_some())?;
                Ok(d)
            })
            .collect()
    }

    /// The tail rotor (blades, radius m, chord m, omega rad/s, position m), or None.
    #[getter]
    fn tail_rotor<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        self.config
            .tail_rotor
            .as_ref()
            .map(|t| {
                let d = PyDict::new(py);
                d.set_item("blades", t.blades)?;
                d.set_item("radius", t.radius)?;
                d.set_item("chord", t.chord)?;
                d.set_item("omega", t.omega)?;
                d.set_item("position", t.position.to_vec())?;
                Ok(d)
            })
            .transpose()
    }

    fn __repr__(&self) -> String {
        let blades: Vec<String> = self
            .config
            .main_rotor
            .iter()
            .map(|r| r.blades.to_string())
            .collect();
        format!(
            "Aircraft({:?}: {} main rotor(s) of {} blades, {} kg)",
            self.source,
            self.config.main_rotor.len(),
            blades.join("+"),
            self.config.mass.mass
        )
    }
}
