//! An FMI 2.0 or FMI 3.0 Co-Simulation FMU from any exporter, opened safely: the archive is
//! checked and unpacked ([`crate::archive`]), its model description read with Schuler's own
//! schema (`model_description`, either version into the same types), and its binary handed to
//! the importer of its version ([`crate::slave`]).

use std::path::Path;

use model_description::{Causality, ModelDescription, ScalarVariable, VariableKind};

use crate::archive;
use crate::error::{ArchiveError, Error, ErrorKind, Result};
use crate::slave::{FmiVersion, Import};
use crate::value::Value;

// The spelling help lives in `crate::names`; this path stays for the runner's
// `cosim::fmu::did_you_mean`.
pub use crate::names::{closest_names, did_you_mean};

/// An unpacked FMU; the temporary folder lives as long as this does.
pub struct Fmu {
    pub(crate) import: Import,
    version: FmiVersion,
    description: ModelDescription,
    platforms: Vec<String>,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("model_name", &self.description.model_name)
            .field("fmi_version", &self.version)
            .field("guid", &self.description.guid)
            .finish()
    }
}

impl Fmu {
    /// Opens an `.fmu` file; every problem is one [`ErrorKind::Archive`] naming the file.
    pub fn open(path: &Path) -> Result<Fmu> {
        Self::open_inner(path).map_err(|source| {
            Error::from(ErrorKind::Archive {
                path: path.to_owned(),
                source,
            })
        })
    }

    fn open_inner(path: &Path) -> Result<Fmu, ArchiveError> {
        let unpacked = archive::unpack(path)?;
        // `fmiVersion` 3.x is read as FMI 3.0; anything else by the FMI 2.0 reader, which
        // refuses other versions by name.
        let version = match ModelDescription::fmi_version(&unpacked.xml) {
            Ok(v) if v.trim().starts_with("3.") => FmiVersion::V3,
            _ => FmiVersion::V2,
        };
        let description = match version {
            FmiVersion::V2 => ModelDescription::from_xml(&unpacked.xml)?,
            FmiVersion::V3 => ModelDescription::from_xml_fmi3(&unpacked.xml)?,
        };
        let identifier = description.co_simulation.model_identifier.clone();
        if identifier.is_empty() {
            return Err(ArchiveError::NotCoSimulation);
        }
        let platforms = archive::platforms_in(unpacked.dir.path());
        let candidates = match version {
            FmiVersion::V2 => archive::binary_entries(&identifier),
            FmiVersion::V3 => archive::binary_entry_fmi3(&identifier)
                .into_iter()
                .collect(),
        };
        let Some(lib) = candidates
            .iter()
            .find(|c| unpacked.dir.path().join(c).is_file())
            .cloned()
        else {
            let entry = candidates
                .first()
                .cloned()
                .unwrap_or_else(|| match version {
                    FmiVersion::V2 => format!("binaries/?/{identifier}"),
                    FmiVersion::V3 => format!("binaries/?-?/{identifier}"),
                });
            return Err(ArchiveError::MissingBinary {
                entry,
                present: platforms,
            });
        };
        let import = Import::new(version, unpacked.dir, &unpacked.xml, &description, &lib)?;
        Ok(Fmu {
            import,
            version,
            description,
            platforms,
        })
    }

    /// Which FMI version it is, and so which calls the master makes on it.
    pub fn fmi_version(&self) -> FmiVersion {
        self.version
    }

    /// The platform folders under `binaries/` that hold a binary (`linux64`, `win64`, ... or
    /// `x86_64-linux`, ...), sorted.
    pub fn platforms(&self) -> &[String] {
        &self.platforms
    }

    /// The model description, as read.
    pub fn description(&self) -> &ModelDescription {
        &self.description
    }

    /// The variable of that name; the error suggests close names.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable> {
        let vars = &self.description.model_variables;
        vars.iter().find(|v| v.name == name).ok_or_else(|| {
            Error::from(ErrorKind::UnknownVariable {
                instance: None,
                name: name.to_owned(),
                suggestions: closest_names(name, vars.iter().map(|v| v.name.as_str())),
            })
        })
    }

    /// The outputs, in model-description order.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.description
            .model_variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    /// A variable's `start` attribute as a typed value, when it has one.
    pub fn start(&self, name: &str) -> Option<Value> {
        start_of(self.variable(name).ok()?)
    }
}

/// A variable's `start` as a typed value.
pub fn start_of(v: &ScalarVariable) -> Option<Value> {
    match &v.kind {
        VariableKind::Real { start, .. } => start.map(Value::Real),
        VariableKind::Integer { start, .. } | VariableKind::Enumeration { start, .. } => {
            start.map(Value::Integer)
        }
        VariableKind::Boolean { start, .. } => start.map(Value::Boolean),
        VariableKind::String { start, .. } => start.clone().map(Value::String),
    }
}
