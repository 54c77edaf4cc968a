//! Analysis on top of the physics: trim (freeze/float Newton-Raphson, periodic trim of the real
//! blades) and linearization (DESIGN.md 4 and 5). Plain Rust; the FMU and the CLI call it.
//!
//! ```
//! use rotorcraft::analysis::condition::{FlightCondition, KNOT};
//! use rotorcraft::analysis::trim::{trim, TrimOptions};
//! use rotorcraft::physics::output_names::Output;
//! use rotorcraft::Model;
//!
//! let model = Model::load("aw09", 10)?; // N_V = 10 virtual blades; 0 = real blades
//! let level = FlightCondition::level(100.0 * KNOT, 300.0);
//! let report = trim(&model, &level, &TrimOptions::default())?;
//! assert!(report.residual < 1e-8);
//! assert!(report.output(Output::Theta) < 0.0); // nose down at 100 kt
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod api;
pub mod condition;
pub mod evaluator;
pub mod harmonics;
pub mod isolated_rotor;
pub mod linearize;
pub mod metrics;
pub mod modes;
pub mod npz;
pub mod passage;
pub mod periodic;
pub mod problem;
pub mod sweep;
pub mod trim;
pub mod trim_error;
