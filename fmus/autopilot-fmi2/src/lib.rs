//! The FMI 2.0 binary of `Autopilot.fmu`: the `fmi2*` entry points over
//! [`autopilot_fmu::AutopilotModel`]. A crate of its own so that the binary exports exactly the functions
//! of FMI 2.0.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

fmi_export::export_fmi2!(autopilot_fmu::AutopilotModel);
