//! The truth-flight FMU (modelIdentifier `truth`). Its physics arrives with the truth-flight
//! issue; until then the crate exports nothing.
