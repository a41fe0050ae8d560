//! The version-neutral core of Schuler's FMI export layer, under `fmi2-export` and
//! `fmi3-export`. It must not know any model's physics, nor how FMUs are packed, imported or
//! flown (the FMU crates', `cosim`'s and the app's), nor the C signatures of either FMI version
//! (each version's crate has its own ABI file and export macro).
//!
//! An FMU crate implements [`Model`] — its variable table, how it builds itself from the
//! parameters, and its step — and calls `fmi2_export::export_fmu!` and
//! `fmi3_export::export_fmu3!` once each. Everything the two versions share is here: the
//! [`Instance`] with its state machine (`state`), argument and value checks; the one
//! [`Component`] behind either version's C pointer, generic over a [`Version`]; FMU state
//! snapshots and their serialized bytes; the C pointer helpers (`ptr`); and the model
//! description, GUID and documentation page generated from the same table.
//!
//! A model says how a step went with [`Done`] or a [`Failure`] of some [`Severity`]; the
//! [`status`] module maps each to its FMI status and state.
//!
//! Value references are indices into [`Model::VARIABLES`]; a model names them with
//! [`vr_of`], [`vrs_of`] and [`run_of`] so that a renamed variable fails to compile instead of
//! reading the wrong slot.

pub mod component;
mod describe;
mod documentation;
mod instance;
mod model;
pub mod ptr;
mod serialize;
pub mod shared;
pub mod state;
pub mod status;
mod values;
mod var;

pub use component::{Component, Version};
pub use describe::{guid, model_description};
pub use documentation::documentation_html;
pub use instance::{
    CAT_ERROR, CAT_EVENTS, CAT_FATAL, CAT_WARNING, Instance, LOG_CATEGORIES, Names, Snapshot,
};
pub use model::{Context, Experiment, Model};
pub use model_description::{Causality, Initial, Variability};
pub use serialize::{deserialize, serialize};
pub use status::{Done, Failure, Result, Severity};
pub use values::Values;
pub use var::{Group, Kind, Var, VarType, concat_tables, run_of, table_len, vr_of, vrs_of};
