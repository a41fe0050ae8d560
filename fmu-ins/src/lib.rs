//! The IMU/INS FMU (modelIdentifier `ins`). Its physics arrives with the IMU/INS issue; until
//! then the crate exports nothing.
