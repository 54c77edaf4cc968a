//! The FMI 3.0 binary of `Turbulence3.fmu`: the `fmi3*` entry points over
//! [`turbulence_fmu::TurbulenceModel`]. A crate of its own so that the binary exports exactly the functions
//! of FMI 3.0.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

fmi_export::export_fmi3!(turbulence_fmu::TurbulenceModel);
