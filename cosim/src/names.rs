//! Names: a variable of an instance, written `instance.variable` ([`VarRef`]), and what the
//! engine (and a program reading its users' names, such as the runner's TOML keys) suggests for
//! a name that is not there ([`closest_names`], [`did_you_mean`]).
//!
//! It must not know FMUs, systems or errors: it sits below [`crate::error`], whose variants
//! carry a [`VarRef`] (`VarRef::parse`, which fails with one, is [`crate::system`]'s).

use std::fmt;

/// A variable of one FMU instance of a [`crate::System`], written `instance.variable`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct VarRef {
    /// The instance name.
    pub fmu: String,
    /// The variable name, as in the FMU's model description.
    pub var: String,
}

impl VarRef {
    /// `fmu.var`.
    pub fn new(fmu: impl Into<String>, var: impl Into<String>) -> VarRef {
        VarRef {
            fmu: fmu.into(),
            var: var.into(),
        }
    }
}

impl fmt::Display for VarRef {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "{}.{}", self.fmu, self.var)
    }
}

/// Names within a small edit distance of `name`, best first, for "did you mean".
pub fn closest_names<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut scored: Vec<(usize, &str)> = candidates
        .map(|c| (edit_distance(name, c), c))
        .filter(|(d, c)| *d <= (name.len().max(c.len()) / 3).max(2))
        .collect();
    scored.sort();
    scored
        .into_iter()
        .take(3)
        .map(|(_, c)| c.to_owned())
        .collect()
}

/// `did you mean A, B? ` for a message's parenthesis, or nothing when no name is close.
pub fn did_you_mean<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> String {
    let close = closest_names(name, candidates);
    if close.is_empty() {
        String::new()
    } else {
        format!("did you mean {}? ", close.join(", "))
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, &cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != cb))
                .min(prev[j + 1] + 1)
                .min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_names_are_suggested() {
        let names = ["v_north", "v_east", "lat", "lon"];
        assert_eq!(closest_names("v_nort", names.into_iter()), ["v_north"]);
        assert!(closest_names("zzzzzzzz", names.into_iter()).is_empty());
    }
}
