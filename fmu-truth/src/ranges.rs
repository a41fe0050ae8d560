//! The ranges the truth's inputs are checked against, for missions and recorded tracks alike.
//!
//! It must not know missions, tracks or FMI: both readers take their checks from here.

pub const ALT_RANGE: (f64, f64) = (-500.0, 100_000.0);

pub fn check_alt(what: &str, h: f64) -> Result<(), String> {
    if (ALT_RANGE.0..=ALT_RANGE.1).contains(&h) {
        Ok(())
    } else {
        Err(format!(
            "{what} {h} m is outside the valid range [{}, {}] m",
            ALT_RANGE.0, ALT_RANGE.1
        ))
    }
}
