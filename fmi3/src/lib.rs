//! The FMI 3.0 binary of the rotorcraft FMU (`Rotorcraft3.so` in `Rotorcraft3.fmu`): the
//! `fmi3*` C entry points of [`fmi_export::export_fmi3!`] over the version-neutral core,
//! serving [`rotorcraft::fmi::rotorcraft::RotorcraftModel`], as `fmus/rotorcraft-fmi2` does
//! for FMI 2.0.
//!
//! A crate of its own so that the binary exports exactly the FMI 3.0 functions: a cdylib
//! exports the `#[no_mangle]` functions of every crate it links, and the `rotorcraft` library
//! has none.
//!
//! Interfaces: Co-Simulation without Event Mode, intermediate update or clocks, and Model
//! Exchange (its continuous states are those the FMU was generated for, see
//! `rotorcraft::fmi::rotorcraft::model_exchange`); see `fmi_export::fmi3::abi`.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

fmi_export::export_fmi3!(rotorcraft::fmi::rotorcraft::RotorcraftModel);
