//! What `schuler fly` flies: a built-in scenario (`london-amsterdam`, `london-glasgow`, the
//! seed's two flights; `leans`, its flight-simulator case on the motion platform; `long-haul`,
//! `transpolar`, great circles of 14 h and 4 h) or a scenario file, turned into a checked
//! [`System`](cosim::System) and [`Options`](cosim::Options).
//!
//! - [`spec`]: the scenario types, which both readers build and neither owns;
//! - [`builtin`]: the built-in scenarios and the default wiring;
//! - [`toml`]: the scenario file reader;
//! - [`prepare`]: a scenario into a [`Flight`], FMUs open and checked; [`wiring`]: its
//!   connections over the default wiring, and nothing the navigation reads left unfed.
//!
//! [`crate::load`] picks the reader: a built-in name, a TOML file, or an SSP ([`crate::ssp`],
//! which builds [`spec`]'s types from above). This module knows its own scenario formats, the
//! flight contract and the engine; not the SSP, what is done with a flight (`fly`, `batch`)
//! nor the command line.
//!
//! # Scenario files
//!
//! A TOML file; every key is optional. The reference, every key with its unit, default and
//! range, is `docs/scenarios.md` (its tables are checked against [`TOP_KEYS`],
//! [`CONNECTION_KEYS`] and the INS FMU by `runner/tests/docs.rs`); [`TEMPLATE`] is the
//! annotated file `schuler scenarios --template` prints. A Real parameter may be a number (SI)
//! or a string with a unit the FMU declares for it (`"0.01 deg/h"`), converted with the FMU's
//! own unit definitions ([`cosim::Value::parse_for`]).
//!
//! A file ending in `.ssp` is read as an SSP 1.0 system instead ([`crate::ssp`]).
//!
//! Mistakes are reported before anything runs, as one line naming the file, line and column:
//! TOML syntax, unknown keys, unknown instances or variables, wrong value types, undeclared
//! units, unknown IMU grades, a step ≤ 0, missing FMU files.

pub mod builtin;
pub mod prepare;
pub mod spec;
pub mod toml;
pub mod wiring;

/// The annotated scenario file `schuler scenarios --template` prints, and docs/scenarios.md
/// shows; it flies as written.
pub const TEMPLATE: &str = include_str!("template.toml");

pub use builtin::{BUILT_IN, default_connections};
pub use prepare::Flight;
pub use spec::{
    ConnectionSpec, DEFAULT_OUTPUT_INTERVAL, DEFAULT_STEP, FlyScenario, FmuSource, Location,
    Overrides, ParamSpec, ParamValue, Set, Wiring, line_column,
};
pub use toml::{CONNECTION_KEYS, TOP_KEYS};
