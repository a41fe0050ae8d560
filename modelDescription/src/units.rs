//! The built-in unit table: every unit an FMU of this project may use, with its SI exponents and
//! display units. Extend [`UNITS`] to add one.

use std::f64::consts::PI;

use crate::{BaseUnit, DisplayUnit, Error, RealAttributes, ScalarVariable, Unit, VariableKind};

struct UnitSpec {
    name: &'static str,
    /// `None`: no `<BaseUnit>` (a fractional exponent, which FMI's integers cannot hold).
    base: Option<BaseUnit>,
    display: &'static [DisplaySpec],
}

/// `display_value = factor * value + offset`.
struct DisplaySpec {
    name: &'static str,
    factor: f64,
    offset: f64,
}

const fn display(name: &'static str, factor: f64) -> DisplaySpec {
    DisplaySpec {
        name,
        factor,
        offset: 0.0,
    }
}

const ONE: BaseUnit = BaseUnit::ONE;
const DEG_PER_RAD: f64 = 180.0 / PI;
/// Standard gravity (CGPM 1901), so 1 µg = 9.80665e-6 m/s².
const MICRO_G: f64 = 9.80665e-6;
const MILLI_G: f64 = 9.80665e-3;
/// 1/√s = 60/√h: a density per √s is 60 times the same per √h.
const SQRT_S_PER_SQRT_H: f64 = 60.0;

/// Written into `<UnitDefinitions>` in this order.
const UNITS: &[UnitSpec] = &[
    UnitSpec {
        name: "1",
        base: Some(ONE),
        // Scale-factor errors, as datasheets give them.
        display: &[display("ppm", 1e6)],
    },
    UnitSpec {
        name: "m",
        base: Some(BaseUnit { m: 1, ..ONE }),
        display: &[display("km", 1e-3)],
    },
    UnitSpec {
        name: "m2",
        base: Some(BaseUnit { m: 2, ..ONE }),
        display: &[],
    },
    UnitSpec {
        name: "m/s",
        base: Some(BaseUnit { m: 1, s: -1, ..ONE }),
        display: &[display("km/h", 3.6)],
    },
    UnitSpec {
        name: "m/s2",
        base: Some(BaseUnit { m: 1, s: -2, ..ONE }),
        display: &[display("ug", 1.0 / MICRO_G), display("mg", 1.0 / MILLI_G)],
    },
    UnitSpec {
        name: "s",
        base: Some(BaseUnit { s: 1, ..ONE }),
        display: &[display("h", 1.0 / 3600.0)],
    },
    UnitSpec {
        name: "1/s",
        base: Some(BaseUnit { s: -1, ..ONE }),
        display: &[],
    },
    UnitSpec {
        name: "rad",
        base: Some(BaseUnit { rad: 1, ..ONE }),
        display: &[display("deg", DEG_PER_RAD), display("mrad", 1e3)],
    },
    UnitSpec {
        name: "rad/s",
        base: Some(BaseUnit {
            rad: 1,
            s: -1,
            ..ONE
        }),
        display: &[
            display("deg/s", DEG_PER_RAD),
            display("deg/h", DEG_PER_RAD * 3600.0),
        ],
    },
    UnitSpec {
        name: "rad/s2",
        base: Some(BaseUnit {
            rad: 1,
            s: -2,
            ..ONE
        }),
        display: &[display("deg/s2", DEG_PER_RAD)],
    },
    // Noise densities: a random walk's 1σ grows with √t. `rad/sqrt(s)` is rad·s^-1/2, which
    // FMI's integer BaseUnit exponents cannot hold, so these declare no BaseUnit.
    UnitSpec {
        name: "rad/sqrt(s)",
        base: None,
        display: &[
            display("deg/sqrt(h)", DEG_PER_RAD * SQRT_S_PER_SQRT_H),
            // (deg/s)/√Hz = deg·s^-1/2, the MEMS datasheets' rate noise density.
            display("deg/s/sqrt(Hz)", DEG_PER_RAD),
        ],
    },
    UnitSpec {
        name: "m/s/sqrt(s)",
        base: None,
        display: &[
            display("m/s/sqrt(h)", SQRT_S_PER_SQRT_H),
            // µg/√Hz = 9.80665e-6 m·s^-3/2.
            display("ug/sqrt(Hz)", 1.0 / MICRO_G),
        ],
    },
    UnitSpec {
        name: "kg",
        base: Some(BaseUnit { kg: 1, ..ONE }),
        display: &[],
    },
    UnitSpec {
        name: "K",
        base: Some(BaseUnit { k: 1, ..ONE }),
        display: &[DisplaySpec {
            name: "degC",
            factor: 1.0,
            offset: -273.15,
        }],
    },
    UnitSpec {
        name: "Pa",
        base: Some(BaseUnit {
            kg: 1,
            m: -1,
            s: -2,
            ..ONE
        }),
        display: &[display("hPa", 1e-2)],
    },
];

impl UnitSpec {
    fn to_unit(&self) -> Unit {
        Unit {
            name: self.name.to_owned(),
            base_unit: self.base,
            display_units: self
                .display
                .iter()
                .map(|d| DisplayUnit {
                    name: d.name.to_owned(),
                    factor: d.factor,
                    offset: d.offset,
                })
                .collect(),
        }
    }
}

fn spec(name: &str) -> Option<&'static UnitSpec> {
    UNITS.iter().find(|u| u.name == name)
}

/// The built-in definition of a unit, if the table has it.
pub fn builtin_unit(name: &str) -> Option<Unit> {
    spec(name).map(UnitSpec::to_unit)
}

/// Unit definitions for the units the variables use (each once, in table order), with all of
/// their display units.
///
/// Fails on the first unit the table lacks, and on a display unit that is not one of its unit's
/// display units or that has no unit.
pub fn unit_definitions(vars: &[ScalarVariable]) -> Result<Vec<Unit>, Error> {
    let mut used = vec![false; UNITS.len()];
    for v in vars {
        let VariableKind::Real { attributes, .. } = &v.kind else {
            continue;
        };
        let RealAttributes {
            unit, display_unit, ..
        } = attributes;
        let Some(unit) = unit else {
            if let Some(display_unit) = display_unit {
                return Err(Error::UnknownDisplayUnit {
                    variable: v.name.clone(),
                    unit: None,
                    display_unit: display_unit.clone(),
                });
            }
            continue;
        };
        let Some(i) = UNITS.iter().position(|u| u.name == unit) else {
            return Err(Error::UnknownUnit {
                variable: v.name.clone(),
                unit: unit.clone(),
            });
        };
        let known = |d: &&String| UNITS[i].display.iter().any(|spec| spec.name == d.as_str());
        if let Some(display_unit) = display_unit.as_ref().filter(|d| !known(d)) {
            return Err(Error::UnknownDisplayUnit {
                variable: v.name.clone(),
                unit: Some(unit.clone()),
                display_unit: display_unit.clone(),
            });
        }
        used[i] = true;
    }
    Ok(UNITS
        .iter()
        .zip(used)
        .filter(|(_, used)| *used)
        .map(|(u, _)| u.to_unit())
        .collect())
}
