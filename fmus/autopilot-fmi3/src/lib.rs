//! The FMI 3.0 binary of `Autopilot3.fmu`: the `fmi3*` entry points over
//! [`autopilot_fmu::AutopilotModel`]. A crate of its own so that the binary exports exactly the functions
//! of FMI 3.0.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

fmi_export::export_fmi3!(autopilot_fmu::AutopilotModel);
