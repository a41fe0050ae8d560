//! What `schuler fly` and `schuler batch` fly, from the argument a user gives: a built-in
//! scenario's name, a scenario file (TOML) or an SSP. The one place that picks the reader:
//! [`crate::scenario`]'s own (built-in, TOML) or [`crate::ssp`]'s, which sits above it.
//!
//! Knows which readers there are and how a file is told apart; not how any of them reads.

use std::path::Path;

use anyhow::{Context, Result, bail};
use cosim::fmu::did_you_mean;

use crate::scenario::{BUILT_IN, FlyScenario};

/// A built-in name, or the path of a scenario file.
pub fn scenario(arg: &str) -> Result<FlyScenario> {
    if let Some(s) = FlyScenario::built_in(arg) {
        return Ok(s);
    }
    let path = Path::new(arg);
    if path.is_file() && path.extension().is_some_and(|x| x == "ssp") {
        return crate::ssp::archive::load(path);
    }
    if path.is_file() {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read the scenario file {arg}"))?;
        return FlyScenario::parse(path, &text);
    }
    if path.is_dir() {
        bail!("scenario {arg} is a directory, not a scenario file (.toml or .ssp)");
    }
    if arg.ends_with(".toml") || arg.ends_with(".ssp") || arg.contains(std::path::MAIN_SEPARATOR) {
        bail!("scenario file {arg} not found");
    }
    let names: Vec<&str> = BUILT_IN.iter().map(|(n, _)| *n).collect();
    let hint = did_you_mean(arg, names.iter().copied());
    bail!(
        "unknown scenario \"{arg}\" ({hint}built in: {}; or the path of a scenario file)",
        names.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scenario_names_are_resolved() {
        assert_eq!(scenario("london-glasgow").unwrap().name, "london-glasgow");
        let e = scenario("london-amsterdan").unwrap_err().to_string();
        assert!(e.contains("did you mean london-amsterdam"), "{e}");
        let e = scenario("nope/x.toml").unwrap_err().to_string();
        assert!(e.contains("not found"), "{e}");
    }
}
