//! Analysis on top of the physics: trim (freeze/float Newton-Raphson, periodic trim of the real
//! blades) and linearization (DESIGN.md 4 and 5). Plain Rust; the FMU and the CLI call it.

pub mod linearize;
pub mod metrics;
pub mod modes;
pub mod passage;
