//! The FMI 2.0 binary of `Turbulence.fmu`: the `fmi2*` entry points over
//! [`turbulence_fmu::TurbulenceModel`]. A crate of its own so that the binary exports exactly the functions
//! of FMI 2.0.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

fmi_export::export_fmi2!(turbulence_fmu::TurbulenceModel);
