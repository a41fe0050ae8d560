//! A test FMU with real dynamics whose exact solution is known:
//! dx/dt = −k·x + u, x(0) = x0. For an input held over a step (zero-order hold) the step
//! x(t+h) = u/k + (x − u/k)·e^(−k·h) is exact, so any master stepping it reproduces
//! x(t) = u/k + (x0 − u/k)·e^(−k·t) for constant u to rounding error.
//!
//! `fail_with` and `fail_after` make its steps end with another status than fmi2OK, so that
//! the tests see how the FMI layer maps what a model returns.

use fmi_export::{Context, Done, Experiment, Failure, Model, Severity, Values, Var, vr_of};
use serde::{Deserialize, Serialize};

const VARIABLES: &[Var] = &[
    Var::param("k", 1.0)
        .unit("1/s")
        .range(0.0, 1e6)
        .describe("Decay rate"),
    Var::param("x0", 1.0).describe("Initial state"),
    Var::param_string("method", "exact")
        .describe("Integration: \"exact\" (exponential) or \"euler\" (explicit Euler sub-steps)"),
    Var::param_int("substeps", 1)
        .range_int(1, 1000)
        .describe("Explicit Euler sub-steps per communication step"),
    Var::param_bool("frozen", false)
        .tunable()
        .describe("Hold the state constant while true"),
    Var::input("u", 0.0).describe("Forcing input"),
    Var::output("x").describe("State"),
    Var::output("der_x")
        .unit("1/s")
        .describe("dx/dt at the communication point"),
    Var::output_int("steps").describe("Number of completed doSteps"),
    Var::param_string("fail_with", "none").describe(
        "Status of the steps that end after fail_after: none, warning, discard, terminate, error or fatal",
    ),
    Var::param("fail_after", 0.0)
        .unit("s")
        .describe("Steps ending after this time end with fail_with"),
];

const K: u32 = vr_of(VARIABLES, "k");
const X0: u32 = vr_of(VARIABLES, "x0");
const METHOD: u32 = vr_of(VARIABLES, "method");
const SUBSTEPS: u32 = vr_of(VARIABLES, "substeps");
const FROZEN: u32 = vr_of(VARIABLES, "frozen");
const U: u32 = vr_of(VARIABLES, "u");
const X: u32 = vr_of(VARIABLES, "x");
const DER_X: u32 = vr_of(VARIABLES, "der_x");
const STEPS: u32 = vr_of(VARIABLES, "steps");
const FAIL_WITH: u32 = vr_of(VARIABLES, "fail_with");
const FAIL_AFTER: u32 = vr_of(VARIABLES, "fail_after");

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
enum Method {
    Exact,
    Euler { substeps: i32 },
}

/// What a step ending after `fail_after` returns.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
enum FailWith {
    None,
    Warning,
    Discard,
    Terminate,
    Error,
    Fatal,
}

impl FailWith {
    const NAMES: [(&str, FailWith); 6] = [
        ("none", FailWith::None),
        ("warning", FailWith::Warning),
        ("discard", FailWith::Discard),
        ("terminate", FailWith::Terminate),
        ("error", FailWith::Error),
        ("fatal", FailWith::Fatal),
    ];

    fn parse(s: &str) -> Result<FailWith, String> {
        Self::NAMES
            .iter()
            .find(|(n, _)| *n == s)
            .map(|&(_, f)| f)
            .ok_or_else(|| {
                let names: Vec<_> = Self::NAMES.iter().map(|(n, _)| *n).collect();
                format!(
                    "parameter \"fail_with\": unknown value \"{s}\" (valid: {})",
                    names.join(", ")
                )
            })
    }

    fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, f)| *f == self)
            .map_or("?", |(n, _)| n)
    }

    fn severity(self) -> Option<Severity> {
        match self {
            FailWith::None | FailWith::Warning => None,
            FailWith::Discard => Some(Severity::Discard),
            FailWith::Terminate => Some(Severity::Terminate),
            FailWith::Error => Some(Severity::Error),
            FailWith::Fatal => Some(Severity::Fatal),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Decay {
    k: f64,
    x: f64,
    method: Method,
    steps: i32,
    fail_with: FailWith,
    fail_after: f64,
}

impl Decay {
    fn why(&self) -> String {
        format!(
            "fail_with = {} after {} s",
            self.fail_with.name(),
            self.fail_after
        )
    }

    fn write_outputs(&self, values: &mut Values) {
        values.set_real(X, self.x);
        values.set_real(DER_X, -self.k * self.x + values.real(U));
        values.set_integer(STEPS, self.steps);
    }
}

impl Model for Decay {
    const MODEL_NAME: &'static str = "Decay";
    const MODEL_IDENTIFIER: &'static str = "decay";
    const DESCRIPTION: &'static str = "First-order decay dx/dt = -k x + u with an exact step";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const VARIABLES: &'static [Var] = VARIABLES;
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start_time: 0.0,
        stop_time: 5.0,
        step_size: 0.01,
    };
    /// x after a step is the state the step reached.
    const DIRECT_FEEDTHROUGH: bool = false;

    fn initialize(_ctx: &Context, values: &mut Values) -> Result<Self, Failure> {
        let method = match values.string(METHOD) {
            "exact" => Method::Exact,
            "euler" => Method::Euler {
                substeps: values.integer(SUBSTEPS),
            },
            other => {
                return Err(format!(
                    "parameter \"method\": unknown value \"{other}\" (valid: exact, euler)"
                )
                .into());
            }
        };
        let model = Decay {
            k: values.real(K),
            x: values.real(X0),
            method,
            steps: 0,
            fail_with: FailWith::parse(values.string(FAIL_WITH))?,
            fail_after: values.real(FAIL_AFTER),
        };
        model.write_outputs(values);
        Ok(model)
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<Done, Failure> {
        let failing = t + h > self.fail_after;
        if failing && let Some(severity) = self.fail_with.severity() {
            // Before any change, as a discarded step must be.
            return Err(Failure::new(severity, self.why()));
        }
        let u = values.real(U);
        if !values.boolean(FROZEN) {
            self.x = match self.method {
                Method::Exact if self.k == 0.0 => self.x + u * h,
                // x·e^(−kh) + u·(1 − e^(−kh))/k, with expm1 so that a small k loses nothing.
                Method::Exact => self.x * (-self.k * h).exp() - u * (-self.k * h).exp_m1() / self.k,
                Method::Euler { substeps } => {
                    let dt = h / f64::from(substeps);
                    (0..substeps).fold(self.x, |x, _| x + dt * (-self.k * x + u))
                }
            };
        }
        self.steps = self.steps.saturating_add(1);
        self.write_outputs(values);
        if failing && self.fail_with == FailWith::Warning {
            return Ok(Done::Warning(self.why()));
        }
        Ok(Done::Ok)
    }
}

fmi2_export::export_fmu!(Decay);
fmi3_export::export_fmu3!(Decay);
