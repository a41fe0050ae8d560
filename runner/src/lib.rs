//! The `schuler` command line is a thin shell over this library: packaging our FMUs, opening
//! any FMI 2.0 FMU safely, running one FMU on its own, and co-simulating coupled FMUs.

pub mod batch;
pub mod csv;
pub mod flight;
pub mod fly;
pub mod fmu;
pub mod master;
pub mod package;
pub mod plot;
pub mod report;
pub mod scenario;
pub mod simulate;
pub mod ssp;
pub mod stats;
