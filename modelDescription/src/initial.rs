//! The causality × variability × initial tables of FMI 2.0.4 §2.2.7.

use crate::{Causality, Initial, Variability};

/// Which row of the `initial` table (cases A–E of the standard) a valid combination falls in.
#[derive(Clone, Copy)]
enum Case {
    /// Only `exact`, the default.
    A,
    /// `approx` or `calculated` (default).
    B,
    /// `exact`, `approx` or `calculated` (default).
    C,
    /// Inputs: no `initial` attribute, start required.
    D,
    /// The independent variable: no `initial` attribute, no start.
    E,
}

fn case(c: Causality, v: Variability) -> Option<Case> {
    use Causality as C;
    use Variability as V;
    match (c, v) {
        (C::Parameter, V::Fixed | V::Tunable) => Some(Case::A),
        (C::Output | C::Local, V::Constant) => Some(Case::A),
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => Some(Case::B),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(Case::C),
        (C::Input, V::Discrete | V::Continuous) => Some(Case::D),
        (C::Independent, V::Continuous) => Some(Case::E),
        _ => None,
    }
}

/// Whether FMI 2.0 allows this causality/variability pair at all.
pub fn is_valid_combination(c: Causality, v: Variability) -> bool {
    case(c, v).is_some()
}

/// Why an invalid causality/variability pair is invalid (reasons (a)–(e) of the standard).
pub(crate) fn invalid_reason(c: Causality, v: Variability) -> Option<&'static str> {
    use Causality as C;
    use Variability as V;
    if is_valid_combination(c, v) {
        return None;
    }
    Some(match (c, v) {
        (C::Parameter | C::CalculatedParameter | C::Input, V::Constant) => {
            "a constant cannot be a parameter or input; use causality=\"local\" or \"output\""
        }
        (C::Parameter | C::CalculatedParameter, _) => "parameters must be fixed or tunable",
        (C::Independent, _) => "the independent variable must be continuous",
        (C::Input, _) => "a fixed or tunable input must be a parameter instead",
        (C::Output, _) => "a fixed or tunable output must be a calculatedParameter instead",
        (C::Local, _) => unreachable!("every local combination is valid"),
    })
}

/// The default `initial` for a causality/variability pair (FMI 2.0.4 §2.2.7 tables); `None` when
/// the pair takes no `initial` (inputs, the independent variable) or is itself invalid.
pub fn default_initial(c: Causality, v: Variability) -> Option<Initial> {
    match case(c, v)? {
        Case::A => Some(Initial::Exact),
        Case::B | Case::C => Some(Initial::Calculated),
        Case::D | Case::E => None,
    }
}

/// The values an explicit `initial` may take for this pair; empty means the attribute must be
/// omitted.
pub fn allowed_initials(c: Causality, v: Variability) -> &'static [Initial] {
    match case(c, v) {
        Some(Case::A) => &[Initial::Exact],
        Some(Case::B) => &[Initial::Approx, Initial::Calculated],
        Some(Case::C) => &[Initial::Exact, Initial::Approx, Initial::Calculated],
        Some(Case::D | Case::E) | None => &[],
    }
}
