//! The `schuler` app: a thin command line over this library, which is the app's work over the
//! engine ([`cosim`]): what is flown (built-in scenarios, scenario files, SSPs), flying it once
//! or as a Monte Carlo batch, and the files, figures and pages of the results. It must not
//! step FMUs itself: everything FMI goes through `cosim`.
//!
//! The modules, from the top of the arrows down (each imports only those below it):
//!
//! - [`cli`]: the clap definitions and what each subcommand does with its arguments (a
//!   `--set` is parsed there, once, into a [`scenario::Set`]);
//! - [`fly`], [`batch`]: flying a scenario once, or N times; [`allan`]: a stationary IMU's
//!   Allan deviation;
//! - [`report`]: the figures and pages of their [`results`];
//! - [`load`]: what is flown, from a built-in name, a TOML file or an SSP: it picks the reader;
//! - [`ssp`]: the SSP reader and writer, over [`scenario`] (it builds [`scenario::spec`]'s
//!   types, and exports a prepared [`scenario::Flight`]);
//! - [`scenario`]: the built-in scenarios, the TOML reader, and a scenario prepared into a
//!   flight; [`run`]: `schuler run`'s text system;
//! - [`dist`] (`schuler export --dist`: the FMUs, the SSP, README.txt, SHA256SUMS), over
//!   [`package`] and [`ssp`];
//! - [`info`], [`package`] (FMU export, the shipped FMUs, FMUs in a zip), [`install`], over
//!   the engine, the [`cosim`] crate; [`platforms`] (the platform table, toolchains, cross
//!   builds) under [`package`];
//! - leaves: [`contract`] (the instances and variables the app relies on), [`console`]
//!   (logger, progress), [`csv`], [`markup`], [`files`], [`stats`], [`places`] (where the
//!   shipped FMUs and scenario files are found).

pub mod allan;
pub mod batch;
pub mod cli;
pub mod console;
pub mod contract;
pub mod csv;
pub mod dist;
pub mod files;
pub mod fly;
pub mod info;
pub mod install;
pub mod load;
pub mod markup;
pub mod package;
pub mod places;
pub mod platforms;
pub mod report;
pub mod results;
pub mod run;
pub mod scenario;
pub mod ssp;
pub mod stats;
