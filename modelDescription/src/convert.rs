//! A Real value written in another unit than its variable's ("25 ug" for a variable in `m/s2`),
//! converted with the units the model description itself declares (FMI 2.0.4 §2.2.2), so any
//! FMU's units work and no table of units is needed by an importer:
//!
//! - the variable's own unit: the value as it is;
//! - a `<DisplayUnit>` of it (`display = factor·value + offset`): `(x − offset)/factor`;
//! - another `<Unit>` of the same `<BaseUnit>` exponents, or one of its display units: through
//!   the SI base (`base = factor·value + offset`), when both units declare a `<BaseUnit>`.
//!
//! Offsets are left out for a `relativeQuantity` (a difference of temperatures has none).
//! Unit names compare without spaces, with `µ`/`μ` as `u`, `°` as `deg` and `√x` as `sqrt(x)`.

use crate::{
    BaseUnit, Error, ModelDescription, RealAttributes, ScalarVariable, Unit, VariableKind,
};

/// How a value in a declared unit becomes a value in the variable's unit.
#[derive(Debug, Clone, Copy)]
struct Path {
    /// A display unit's factor and offset, undone first.
    display: Option<(f64, f64)>,
    /// From this unit's base to the variable's unit's base.
    base: Option<(BaseUnit, BaseUnit)>,
}

impl Path {
    const SAME: Path = Path {
        display: None,
        base: None,
    };

    fn apply(&self, x: f64, relative: bool) -> f64 {
        let off = |o: f64| if relative { 0.0 } else { o };
        let mut v = x;
        if let Some((factor, offset)) = self.display {
            v = (v - off(offset)) / factor;
        }
        if let Some((from, to)) = self.base {
            v = (from.factor * v + off(from.offset) - off(to.offset)) / to.factor;
        }
        v
    }
}

fn same_dimension(a: &BaseUnit, b: &BaseUnit) -> bool {
    (a.kg, a.m, a.s, a.a, a.k, a.mol, a.cd, a.rad) == (b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad)
}

/// A unit name as compared: no spaces, `µ`/`μ` → `u`, `°` → `deg`, `√x` → `sqrt(x)`.
pub fn normalize_unit(name: &str) -> String {
    let mut out = String::new();
    let mut chars = name.chars().filter(|c| !c.is_whitespace()).peekable();
    while let Some(c) = chars.next() {
        match c {
            'µ' | 'μ' => out.push('u'),
            '°' => out.push_str("deg"),
            '√' if chars.peek() == Some(&'(') => out.push_str("sqrt"),
            '√' => {
                out.push_str("sqrt(");
                while let Some(&n) = chars.peek() {
                    if !n.is_alphanumeric() {
                        break;
                    }
                    out.push(n);
                    chars.next();
                }
                out.push(')');
            }
            c => out.push(c),
        }
    }
    out
}

impl ModelDescription {
    /// Every unit a value of `var` may be written in, by name, with how it converts: its own
    /// unit, that unit's display units, then the other units of the same base and theirs.
    fn unit_paths<'a>(&'a self, var: &'a ScalarVariable) -> Vec<(&'a str, Path)> {
        let VariableKind::Real { attributes, .. } = &var.kind else {
            return Vec::new();
        };
        let Some(unit) = &attributes.unit else {
            return Vec::new();
        };
        let mut paths = vec![(unit.as_str(), Path::SAME)];
        let Some(own) = self.unit(unit) else {
            return paths;
        };
        let displays = |u: &'a Unit, base: Option<(BaseUnit, BaseUnit)>| {
            u.display_units.iter().map(move |d| {
                (
                    d.name.as_str(),
                    Path {
                        display: Some((d.factor, d.offset)),
                        base,
                    },
                )
            })
        };
        paths.extend(displays(own, None));
        if let Some(to) = own.base_unit {
            for other in &self.unit_definitions {
                let Some(from) = other.base_unit else {
                    continue;
                };
                if other.name == own.name || !same_dimension(&from, &to) {
                    continue;
                }
                let base = Some((from, to));
                paths.push((
                    other.name.as_str(),
                    Path {
                        display: None,
                        base,
                    },
                ));
                paths.extend(displays(other, base));
            }
        }
        paths
    }

    /// The names of the units a value of `var` may be written in ([`Self::convert_to_unit_of`]),
    /// each once, its own unit first; empty for a variable without a unit.
    pub fn units_for(&self, var: &ScalarVariable) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for (name, _) in self.unit_paths(var) {
            if !names.iter().any(|n| n == name) {
                names.push(name.to_owned());
            }
        }
        names
    }

    /// `x`, written in the unit named `unit`, as a value of `var` in the variable's own unit;
    /// [`Error::UndeclaredUnit`] (listing the units there are) for a unit the description does
    /// not declare for it.
    pub fn convert_to_unit_of(
        &self,
        var: &ScalarVariable,
        x: f64,
        unit: &str,
    ) -> Result<f64, Error> {
        let wanted = normalize_unit(unit);
        let relative = matches!(
            var.kind,
            VariableKind::Real {
                attributes: RealAttributes {
                    relative_quantity: true,
                    ..
                },
                ..
            }
        );
        self.unit_paths(var)
            .into_iter()
            .find(|(name, _)| normalize_unit(name) == wanted)
            .map(|(_, path)| path.apply(x, relative))
            .ok_or_else(|| Error::UndeclaredUnit {
                variable: var.name.clone(),
                unit: unit.to_owned(),
                declared: self.units_for(var),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_compare_as_people_write_them() {
        assert_eq!(normalize_unit("µg"), "ug");
        assert_eq!(normalize_unit("μg"), "ug");
        assert_eq!(normalize_unit("°/√h"), "deg/sqrt(h)");
        assert_eq!(normalize_unit("m/s/√(h)"), "m/s/sqrt(h)");
        assert_eq!(normalize_unit(" deg / h "), "deg/h");
    }
}
