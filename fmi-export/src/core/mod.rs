//! The version-neutral FMI core: the co-simulation (and Model Exchange) slave of both FMI 2.0
//! and FMI 3.0 in plain Rust, generic over the model it serves ([`model::FmuModel`]); no model
//! here and no pointers (the ABI modules [`crate::fmi2`] and [`crate::fmi3`] translate C calls).
//!
//! - [`model`]: the trait a model implements, the instance context it sees, failures;
//! - [`instance`]: the generic instance: calling sequence, getters and setters, steps, FMU-state
//!   framing, Model Exchange modes, status functions;
//! - [`state_machine`]: the calling sequence of each version (states, allowed functions);
//! - [`logger`]: statuses, log categories, the message format;
//! - [`serialize`]: FMU states and their byte format, over the [`bytes`] writer and reader;
//! - [`simple`]: the variable store and checks of models with a plain variable table;
//! - [`table`], [`value`]: the types of a generated variable table and of a value;
//! - [`uri`]: `fmuResourceLocation` to a path.

pub mod bytes;
pub mod instance;
pub mod logger;
pub mod model;
pub mod serialize;
pub mod simple;
pub mod state_machine;
pub mod table;
pub mod uri;
pub mod value;
