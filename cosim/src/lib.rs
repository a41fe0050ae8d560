//! `cosim`: Schuler's co-simulation engine, a library a Rust program can use without the CLI.
//!
//! It owns: opening an FMI 2.0 or FMI 3.0 Co-Simulation FMU from any exporter safely ([`Fmu`],
//! the archive checked before anything is unpacked), its model description read with the one
//! schema of the workspace (`model_description`), the FMI calls of either version (one
//! private module, `slave`), typed [`Value`]s carried unchanged from whoever wrote them to
//! `fmi2SetXXX`/`fmi3SetXXX` and read back as [`Outputs`], the [`System`] (FMUs, connections,
//! parameter connections, start values), the run's [`Options`] (`options`), the time [`Grid`]
//! computed once, the step order, and the [`Master`] that steps a system by Gauss–Seidel or
//! Jacobi. Names are the `names` module's: a variable of an instance ([`VarRef`]) and the
//! "did you mean" of a misspelt one. Every failure is a variant of [`Error`] (`error`, below
//! every other module).
//!
//! It must not know about flights, scenarios, plots, files of results or a command line: those
//! belong to the `schuler` app (`runner/`).
//!
//! ```no_run
//! use cosim::{Fmu, Master, Options, System};
//!
//! let mut system = System::new();
//! system.add_fmu("truth", Fmu::open("target/fmu/truth.fmu".as_ref())?)?;
//! system.add_fmu("ins", Fmu::open("target/fmu/ins.fmu".as_ref())?)?;
//! system.connect_by_name("truth", "ins", cosim::Kind::Input, "")?;
//! let mut master = Master::new(&system, Options::new(60.0, 0.01))?;
//! master.run(|t, out| {
//!     println!("{t} {:?}", out.real("ins.lat"));
//!     Ok(())
//! })?;
//! # Ok::<(), cosim::Error>(())
//! ```

#![warn(missing_docs)]

pub mod archive;
mod calls;
pub mod error;
pub mod fmu;
pub mod grid;
pub mod master;
pub mod names;
pub mod options;
mod order;
mod slave;
pub mod system;
pub mod value;

pub use error::{ArchiveError, CallStatus, Error, ErrorKind, GridError, Result};
pub use fmu::Fmu;
pub use grid::Grid;
pub use master::{Master, RunSummary, Stop, probe};
pub use model_description;
pub use names::VarRef;
pub use options::{Algorithm, Options};
pub use slave::FmiVersion;
pub use system::{Connection, Kind, System};
pub use value::{Outputs, Value, VarType};
