//! A value as an FMU holds it, carried typed from wherever it was written to `fmi2SetXXX`.
//!
//! Text is parsed once, at the edge ([`Value::parse`], by the variable's declared type), so a
//! value never travels as a string between two typed ends. A Real may be written with a unit
//! (`"25 ug"`, [`Value::parse_for`]), converted with the units the FMU itself declares.
//!
//! The [`Outputs`] of a communication point, what the master hands a run's callback, are
//! values under their `instance.variable` names.

use std::fmt;

use crate::error::{Error, ErrorKind, Result};
use model_description::{ModelDescription, ScalarVariable};

/// The type a variable is got and set as: the one definition, in the schema crate.
pub use model_description::VarType;

/// A value of one of the four FMI 2.0 types.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A Real.
    Real(f64),
    /// An Integer (or enumeration).
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
    /// A String (without NUL).
    String(String),
}

impl Value {
    /// The value's type.
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }

    /// A value from the text a user typed, by the variable's type: numbers as Rust parses
    /// them, Booleans `true`/`false`/`1`/`0` (xs:boolean), Strings as given.
    pub fn parse(text: &str, ty: VarType) -> Result<Value> {
        let t = text.trim();
        let bad = || {
            Error::from(ErrorKind::BadValue {
                text: text.to_owned(),
                expected: ty,
            })
        };
        Ok(match ty {
            VarType::Real => Value::Real(t.parse().map_err(|_| bad())?),
            VarType::Integer => Value::Integer(t.parse().map_err(|_| bad())?),
            VarType::Boolean => Value::Boolean(match t {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad()),
            }),
            VarType::String => Value::String(text.to_owned()),
        })
    }

    /// A value for `var` of `md` from the text a user typed: as [`Value::parse`], and for a
    /// Real also a number and a unit, `"0.01 deg/h"`, converted into the variable's unit with
    /// the units `md` declares for it (its own, its display units, units of the same base;
    /// [`ModelDescription::convert_to_unit_of`]); a unit not declared for it is an error
    /// listing those that are.
    pub fn parse_for(text: &str, var: &ScalarVariable, md: &ModelDescription) -> Result<Value> {
        let ty = var.kind.var_type();
        if ty != VarType::Real {
            return Value::parse(text, ty);
        }
        let t = text.trim();
        if let Ok(x) = t.parse() {
            return Ok(Value::Real(x));
        }
        let bad = || {
            Error::from(ErrorKind::BadValue {
                text: text.to_owned(),
                expected: ty,
            })
        };
        let (number, unit) = t.split_once(char::is_whitespace).ok_or_else(bad)?;
        let x: f64 = number.parse().map_err(|_| bad())?;
        md.convert_to_unit_of(var, x, unit.trim())
            .map(Value::Real)
            .map_err(|e| ErrorKind::Unit(e).into())
    }

    /// The value as a Real, for plots and statistics: Integers and Booleans widened exactly,
    /// a String not a number.
    pub fn as_f64(&self) -> f64 {
        match self {
            Value::Real(x) => *x,
            Value::Integer(i) => f64::from(*i),
            Value::Boolean(b) => f64::from(u8::from(*b)),
            Value::String(_) => f64::NAN,
        }
    }
}

/// The value as a person writes it: Reals in shortest round-trip form (`0.1`, `1e-7`),
/// Booleans `true`/`false`, Strings as they are.
impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x:?}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => f.write_str(s),
        }
    }
}

impl From<f64> for Value {
    fn from(x: f64) -> Value {
        Value::Real(x)
    }
}

impl From<i32> for Value {
    fn from(x: i32) -> Value {
        Value::Integer(x)
    }
}

impl From<bool> for Value {
    fn from(x: bool) -> Value {
        Value::Boolean(x)
    }
}

impl From<&str> for Value {
    fn from(x: &str) -> Value {
        Value::String(x.to_owned())
    }
}

impl From<String> for Value {
    fn from(x: String) -> Value {
        Value::String(x)
    }
}

/// The recorded variables at one communication point; the names are `instance.variable`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Outputs {
    pub(crate) names: Vec<String>,
    pub(crate) values: Vec<Value>,
}

impl Outputs {
    /// `instance.variable` of each column.
    pub fn names(&self) -> &[String] {
        &self.names
    }
    /// The values, in the order of [`Outputs::names`].
    pub fn values(&self) -> &[Value] {
        &self.values
    }
    /// A value by name.
    pub fn get(&self, name: &str) -> Option<&Value> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.values[i])
    }
    /// A Real by name; `None` for an unknown name or another type.
    pub fn real(&self, name: &str) -> Option<f64> {
        match self.get(name)? {
            Value::Real(x) => Some(*x),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_parsed_by_the_variables_type() {
        assert_eq!(
            Value::parse(" 2.5", VarType::Real).unwrap(),
            Value::Real(2.5)
        );
        assert_eq!(
            Value::parse("-3", VarType::Integer).unwrap(),
            Value::Integer(-3)
        );
        assert_eq!(
            Value::parse("1", VarType::Boolean).unwrap(),
            Value::Boolean(true)
        );
        assert_eq!(
            Value::parse(" a b", VarType::String).unwrap(),
            Value::String(" a b".into())
        );
        for (text, ty) in [
            ("x", VarType::Real),
            ("2.5", VarType::Integer),
            ("yes", VarType::Boolean),
        ] {
            assert!(
                matches!(Value::parse(text, ty).map_err(Error::into_kind), Err(ErrorKind::BadValue { expected, .. }) if expected == ty),
                "{text} as {ty}"
            );
        }
    }
}
