//! The FMI 2.0 binary of the rotorcraft FMU (`Rotorcraft.so` in `Rotorcraft.fmu`): the `fmi2*`
//! C entry points of [`fmi_export::export_fmi2!`] over the version-neutral core, serving
//! [`rotorcraft::fmi::rotorcraft::RotorcraftModel`].
//!
//! A crate of its own so that the binary exports exactly the FMI 2.0 functions (the FMI 3.0
//! binary is `fmi3/`): a cdylib exports the `#[no_mangle]` functions of every crate it links,
//! and the `rotorcraft` library has none.
//!
//! Interfaces: Co-Simulation and Model Exchange (its continuous states are those the FMU was
//! generated for, see `rotorcraft::fmi::rotorcraft::model_exchange`).

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

fmi_export::export_fmi2!(rotorcraft::fmi::rotorcraft::RotorcraftModel);

#[cfg(test)]
mod tests;
