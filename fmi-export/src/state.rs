//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4 §4.2.4) as a table of which calls each
//! state allows, the same masks the Modelica Reference FMUs' `fmi2Functions.c` uses; FMI 3.0's
//! states map onto it (see `fmi3-export`). It must not know instances or C functions.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl State {
    const fn bit(self) -> u32 {
        1 << self as u32
    }
}

/// A set of states, written with `|`.
#[derive(Debug, Clone, Copy)]
pub struct Mask(u32);

impl std::ops::BitOr<State> for State {
    type Output = Mask;
    fn bitor(self, rhs: State) -> Mask {
        Mask(self.bit() | rhs.bit())
    }
}
impl std::ops::BitOr<State> for Mask {
    type Output = Mask;
    fn bitor(self, rhs: State) -> Mask {
        Mask(self.0 | rhs.bit())
    }
}
impl From<State> for Mask {
    fn from(s: State) -> Mask {
        Mask(s.bit())
    }
}

impl Mask {
    pub fn allows(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }
}

use State::*;

/// Any state in which the instance still exists and is not broken beyond repair.
pub fn alive() -> Mask {
    Instantiated | InitializationMode | StepComplete | StepFailed | Terminated | Error
}
pub fn set_debug_logging() -> Mask {
    alive()
}
pub fn setup_experiment() -> Mask {
    Instantiated.into()
}
pub fn enter_initialization_mode() -> Mask {
    Instantiated.into()
}
pub fn exit_initialization_mode() -> Mask {
    InitializationMode.into()
}
pub fn terminate() -> Mask {
    StepComplete | StepFailed
}
pub fn reset() -> Mask {
    alive()
}
pub fn get_values() -> Mask {
    InitializationMode | StepComplete | StepFailed | Terminated | Error
}
pub fn set_values() -> Mask {
    Instantiated | InitializationMode | StepComplete
}
pub fn fmu_state() -> Mask {
    alive()
}
pub fn do_step() -> Mask {
    StepComplete.into()
}
pub fn get_status() -> Mask {
    StepComplete | StepFailed | Terminated
}
