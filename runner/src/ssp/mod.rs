//! SSP 1.0 (System Structure and Parameterization): `schuler export --ssp` writes the default
//! flight as `flight.ssp`, and `schuler fly FILE.ssp` flies an SSP.
//!
//! # The archive
//!
//! ```text
//! flight.ssp                      a zip archive
//! ├── SystemStructure.ssd         the system structure description (below)
//! └── resources/
//!     ├── truth.fmu               copies of the exported FMUs, stored uncompressed
//!     └── ins.fmu
//! ```
//!
//! # The SSD `export --ssp` writes
//!
//! ```text
//! ssd:SystemStructureDescription  version 1.0, name "flight", generationTool "schuler …"
//! ├── ssd:System "flight"
//! │   ├── ssd:Elements
//! │   │   ├── ssd:Component "truth"   type application/x-fmu-sharedlibrary,
//! │   │   │   │                       source resources/truth.fmu, implementation CoSimulation
//! │   │   │   ├── ssd:Connectors      every output (kind output), the parameters bound
//! │   │   │   │                       (kind parameter); each with its ssc:Real … type and unit
//! │   │   │   └── ssd:ParameterBindings/ParameterBinding/ParameterValues/ssv:ParameterSet
//! │   │   │                           mission = "london-amsterdam"
//! │   │   └── ssd:Component "ins"     source resources/ins.fmu
//! │   │       ├── ssd:Connectors      the connected inputs, the bound parameters, every output
//! │   │       └── … ssv:ParameterSet  imu_grade, seed, lat0 … yaw0 (see below)
//! │   └── ssd:Connections             truth.alt → ins.alt_ref, and truth.x → ins.x for the 12
//! │                                   IMU signals dtheta_*, dvel_*, f_*, w_*
//! ├── ssd:Units                       the units of the connectors as SI exponents
//! ├── ssd:DefaultExperiment           startTime 0, stopTime 3600
//! └── ssd:Annotations/ssc:Annotation  type "com.github.schuler-nav.schuler": a schuler:Fly
//!                                     element with the step (0.01), outputInterval (1) and
//!                                     algorithm (gauss-seidel) of `schuler fly`
//! ```
//!
//! # The INS's initial state is bound, not connected
//!
//! `fly`'s default wiring sets the INS's `lat0` … `yaw0` from the truth's `lat` … `yaw` during
//! initialization (an output → parameter connection). SSP 1.0 can draw that as a connection
//! to a connector of kind `parameter`, but fmpy 0.3.32's `simulate_ssp` would ignore it: it
//! copies values only into connectors of kind `input`, and only after each step. (It ignores
//! the SSD's parameter bindings too, applying just a ParameterSet its caller passes, and it
//! cannot set String parameters; `tests/python/test_ssp.py` passes it the bindings.) So the
//! export initializes the system once through the [`Master`](cosim::Master) (one step) and binds `lat0` …
//! `yaw0` to the values the truth gave at t = 0, written so that they read back to the same
//! doubles: `schuler fly flight.ssp` flies exactly what `schuler fly london-amsterdam` flies.
//! The price: the bound values describe this mission; a tool that changes the truth's mission
//! must rebind them.
//!
//! # What `fly` reads
//!
//! One system of FMU components (type `application/x-fmu-sharedlibrary`, source an entry of
//! the archive), their connectors, connections between components (output → input, carried
//! every step; output → parameter, set once at initialization), parameter bindings with
//! inline `ssv:ParameterSet`s or `.ssv` files of the archive, on the components (bare names) or
//! on the system (`component.variable`; a binding's `prefix` is prepended), later bindings and
//! system bindings taking priority; `DefaultExperiment` (startTime 0) and the annotation above.
//! Nested systems, signal dictionaries, parameter mappings, connections to the system's own
//! connectors and transformations on connections are refused with a message naming the
//! `SystemStructure.ssd` line. Like a scenario file, the SSP must name its instances `truth`
//! and `ins`, and the command line's options override it.
//!
//! - [`ssd`]: the SSD as data ([`Ssd`] and its parts);
//! - [`write`](mod@write): an [`Ssd`] as SSD text and an SSP archive;
//! - [`export`](mod@export): the default flight as an [`Ssd`] (`schuler export --ssp`);
//! - [`read`]: SSD text into an [`Ssd`], and an [`Ssd`] into a
//!   [`FlyScenario`](crate::scenario::spec::FlyScenario);
//! - [`archive`]: the zip archive: reading an SSP file (the FMUs it holds are opened by
//!   [`crate::package::open_archived`]).
//!
//! The SSP side sits above [`crate::scenario`]: it knows the scenario types
//! ([`crate::scenario::spec`]), the prepared flight it exports, the zip helpers of
//! [`crate::package`] and the engine; not the TOML reader, nor what is done with a flight.
//! The scenario side does not know it ([`crate::load`] picks the reader).

pub mod archive;
pub mod export;
pub mod read;
pub mod ssd;
pub mod write;

pub use archive::load;
pub use export::{export, from_flight};
pub use read::parse_ssd;
pub use ssd::*;
pub use write::{base_unit, ssd_xml, write_ssp};

#[cfg(test)]
mod tests;
