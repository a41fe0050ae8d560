//! The `schuler` command line is a thin shell over this library: packaging our FMUs, opening
//! any FMI 2.0 FMU safely, and running one FMU on its own.

pub mod csv;
pub mod fmu;
pub mod package;
pub mod simulate;
