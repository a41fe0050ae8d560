use std::fmt;

/// Errors from building or writing a model description; every message is one line.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A string is not one of the values an enumerated attribute allows.
    UnknownAttributeValue {
        attribute: &'static str,
        value: String,
    },
    /// A variable uses a unit missing from the built-in table.
    UnknownUnit { variable: String, unit: String },
    /// A variable's display unit is not one of its unit's display units (or it has no unit).
    UnknownDisplayUnit {
        variable: String,
        unit: Option<String>,
        display_unit: String,
    },
    /// `inf`/`NaN` have no place in `xs:double` as FMI uses it.
    NonFinite { location: String, value: f64 },
    /// A character XML 1.0 cannot represent (e.g. U+0000).
    IllegalCharacter { location: String, character: char },
    /// The serializer itself failed.
    Xml(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::UnknownAttributeValue { attribute, value } => {
                write!(f, "{value:?} is not a valid value of {attribute}")
            }
            Error::UnknownUnit { variable, unit } => {
                write!(
                    f,
                    "variable \"{variable}\": unit \"{unit}\" is not in the unit table"
                )
            }
            Error::UnknownDisplayUnit {
                variable,
                unit: Some(unit),
                display_unit,
            } => write!(
                f,
                "variable \"{variable}\": display unit \"{display_unit}\" is not defined for unit \"{unit}\""
            ),
            Error::UnknownDisplayUnit {
                variable,
                unit: None,
                display_unit,
            } => write!(
                f,
                "variable \"{variable}\": display unit \"{display_unit}\" given without a unit"
            ),
            Error::NonFinite { location, value } => {
                write!(f, "{location}: {value} cannot be written as xs:double")
            }
            Error::IllegalCharacter {
                location,
                character,
            } => write!(
                f,
                "{location}: character U+{:04X} cannot appear in XML 1.0",
                u32::from(*character)
            ),
            Error::Xml(message) => write!(f, "XML serialization failed: {message}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<quick_xml::SeError> for Error {
    fn from(e: quick_xml::SeError) -> Self {
        Error::Xml(e.to_string().replace('\n', " "))
    }
}
