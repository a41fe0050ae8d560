//! The model trait: what an FMU crate implements (its variable table, how it builds itself
//! from the parameters, its step) and what it may know of its instance. It must not know any
//! FMI version's C interface: a model is exported by `fmi2-export` and `fmi3-export` alike.

#[cfg(doc)]
use crate::status::Severity;
use crate::status::{Done, Failure};
use crate::values::Values;
use crate::var::Var;

/// What a model may know about its instance when it builds itself.
#[derive(Debug, Clone, Copy)]
pub struct Context<'a> {
    pub instance_name: &'a str,
    /// The unpacked `resources/` folder, when the importer gave one.
    pub resources: Option<&'a std::path::Path>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
}

/// The `DefaultExperiment` of the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// A co-simulation model: a variable table, an initialization and a step.
///
/// The model is rebuilt by [`Model::initialize`] from the values of its parameters whenever
/// they change before the end of initialization, and it is cloned and serialized as part of the
/// FMU state, so it holds only plain data.
pub trait Model: Sized + Clone + serde::Serialize + serde::de::DeserializeOwned + 'static {
    const MODEL_NAME: &'static str;
    /// The FMI `modelIdentifier`: the name of the shared library in the FMU.
    const MODEL_IDENTIFIER: &'static str;
    const DESCRIPTION: &'static str;
    const VERSION: &'static str;
    const VARIABLES: &'static [Var];
    const DEFAULT_EXPERIMENT: Experiment;
    /// Whether an output read between steps depends on the inputs set since the last step
    /// (direct feedthrough): true only when [`Model::refresh_outputs`] reads inputs. It decides
    /// the `dependencies` of `<ModelStructure>`: with `false` no output depends on any input.
    const DIRECT_FEEDTHROUGH: bool;
    /// Where the equations come from (papers, books, standards, with sections), one a line of
    /// the list in `documentation/index.html`.
    const SOURCES: &'static [&'static str] = &[];

    /// Builds the model from the parameter and input values at the start time and writes the
    /// initial outputs. An `Err` names the offending parameter and its valid range; it is an
    /// fmi2Error (a discard counts as one: there is no step to retry) or an fmi2Fatal, see
    /// [`Severity`]. A `String` or `&str` converts into an error with `?` or `.into()`.
    fn initialize(ctx: &Context, values: &mut Values) -> Result<Self, Failure>;

    /// Advances from `t` to `t + h`: reads the inputs from `values` and writes the outputs, or
    /// leaves the costly ones to [`Model::refresh_outputs`].
    ///
    /// [`Done::Warning`] reports a step taken with a caveat (fmi2Warning). A [`Failure`] of
    /// severity [`Severity::Discard`] or [`Severity::Terminate`] means the step was not taken:
    /// return it before changing the model, since the instance stays at `t` and the master may
    /// read the outputs there. The table of [`crate::status`] gives every mapping.
    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<Done, Failure>;

    /// The group of outputs that [`Model::refresh_outputs`] computes a variable in, as a bit
    /// (bits 0–30); 0 for one in no group. The FMI layer ORs the groups of the value
    /// references a get asks for in the pass that checks them.
    fn output_group(_vr: u32) -> u32 {
        0
    }

    /// Writes outputs computed only when read, so that a master that reads a model's outputs
    /// only at its output interval, or only some of them, does not pay for all at every step.
    ///
    /// Called after a step, before an `fmi2GetXXX` that reads outputs, with the
    /// [`Model::output_group`]s of the value references asked for ORed together; it must
    /// write at least those groups (a model without groups: all its outputs). Returns whether
    /// every output is now current: until it does, the next read calls it again.
    fn refresh_outputs(&mut self, _values: &mut Values, _groups: u32) -> bool {
        true
    }
}
