//! The `.fmu` zip archive: checked and unpacked so that no entry lands outside the temporary
//! folder, and written (for FMUs whose binary generates its own model description).

use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};

use crate::error::{ArchiveError, Error, ErrorKind, Result};

/// Refuses names that would leave the extraction folder: absolute, with a drive or `..`.
pub(crate) fn checked_entry_name(name: &str) -> Result<&Path, ArchiveError> {
    let path = Path::new(name);
    let escapes = name.starts_with('/')
        || name.starts_with('\\')
        || name.contains('\\')
        || path.components().any(|c| {
            matches!(
                c,
                Component::ParentDir | Component::RootDir | Component::Prefix(_)
            )
        });
    if escapes {
        return Err(ArchiveError::Escapes(name.to_owned()));
    }
    Ok(path)
}

fn zip_error(e: zip::result::ZipError) -> ArchiveError {
    match e {
        zip::result::ZipError::InvalidArchive(_) | zip::result::ZipError::UnsupportedArchive(_) => {
            ArchiveError::NotZip
        }
        e => ArchiveError::Zip(e.to_string()),
    }
}

/// An archive's `modelDescription.xml` and the folder it was unpacked into (removed on drop).
pub(crate) struct Unpacked {
    pub xml: String,
    pub dir: tempfile::TempDir,
}

/// Checks every entry name first, reads the model description, then unpacks.
pub(crate) fn unpack(path: &Path) -> Result<Unpacked, ArchiveError> {
    let file = std::fs::File::open(path).map_err(ArchiveError::Open)?;
    let mut archive = zip::ZipArchive::new(file).map_err(zip_error)?;
    for i in 0..archive.len() {
        let entry = archive.by_index_raw(i).map_err(zip_error)?;
        checked_entry_name(entry.name())?;
    }
    let xml = {
        let mut entry = archive
            .by_name("modelDescription.xml")
            .map_err(|_| ArchiveError::NoModelDescription)?;
        let mut xml = String::new();
        entry
            .read_to_string(&mut xml)
            .map_err(|_| ArchiveError::NotUtf8)?;
        xml
    };
    let unpack_error = |entry: &Path| {
        let entry = entry.display().to_string();
        move |source| ArchiveError::Unpack { entry, source }
    };
    let dir = tempfile::Builder::new()
        .prefix("schuler-fmu")
        .tempdir()
        .map_err(unpack_error(Path::new("a temporary folder")))?;
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(zip_error)?;
        let rel = checked_entry_name(entry.name())?.to_path_buf();
        let dest = dir.path().join(&rel);
        if entry.is_dir() {
            std::fs::create_dir_all(&dest).map_err(unpack_error(&rel))?;
            continue;
        }
        if let Some(parent) = dest.parent() {
            std::fs::create_dir_all(parent).map_err(unpack_error(&rel))?;
        }
        let mut out = std::fs::File::create(&dest).map_err(unpack_error(&rel))?;
        std::io::copy(&mut entry, &mut out).map_err(unpack_error(&rel))?;
    }
    std::fs::create_dir_all(dir.path().join("resources"))
        .map_err(unpack_error(Path::new("resources")))?;
    Ok(Unpacked { xml, dir })
}

/// The platform folder of FMI 2.0 (§2.4) for the machine we run on.
pub fn platform_folder() -> Option<&'static str> {
    platform_folders().first().copied()
}

/// The FMI 2.0 platform folders a binary for the machine we run on may be in, best first: on
/// an Apple silicon Mac `aarch64-darwin` (as the Modelica Reference FMUs name it), then the
/// standard's `darwin64`.
pub fn platform_folders() -> &'static [&'static str] {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64" | "aarch64") => &["linux64"],
        ("linux", "x86") => &["linux32"],
        ("windows", "x86_64") => &["win64"],
        ("macos", "aarch64") => &["aarch64-darwin", "darwin64"],
        ("macos", _) => &["darwin64"],
        _ => &[],
    }
}

/// The platform folder of FMI 3.0 (§2.5.1.1, `<arch>-<os>`) for the machine we run on.
pub fn platform_tuple() -> Option<&'static str> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Some("x86_64-linux"),
        ("linux", "aarch64") => Some("aarch64-linux"),
        ("linux", "x86") => Some("x86-linux"),
        ("windows", "x86_64") => Some("x86_64-windows"),
        ("macos", "x86_64") => Some("x86_64-darwin"),
        ("macos", "aarch64") => Some("aarch64-darwin"),
        _ => None,
    }
}

/// The machine we run on, as `<arch>-<os>` (`x86_64-linux`), for messages.
pub fn running_platform() -> String {
    format!("{}-{}", std::env::consts::ARCH, std::env::consts::OS)
}

/// The path of an FMI 3.0 FMU's binary inside the archive: `binaries/<arch>-<os>/<id><suffix>`.
pub fn binary_entry_fmi3(model_identifier: &str) -> Result<String> {
    entry_in(platform_tuple(), "FMI 3.0 platform tuple", model_identifier)
}

/// The path of an FMU's binary inside the archive: `binaries/<platform>/<id><suffix>`.
pub fn binary_entry(model_identifier: &str) -> Result<String> {
    entry_in(
        platform_folder(),
        "FMI 2.0 platform folder",
        model_identifier,
    )
}

/// The entries an FMI 2.0 binary for this machine may have, best first ([`platform_folders`]).
pub(crate) fn binary_entries(model_identifier: &str) -> Vec<String> {
    platform_folders()
        .iter()
        .map(|p| binary_path(p, model_identifier))
        .collect()
}

fn binary_path(platform: &str, model_identifier: &str) -> String {
    format!(
        "binaries/{platform}/{model_identifier}{}",
        std::env::consts::DLL_SUFFIX
    )
}

/// The platform folders under an unpacked FMU's `binaries/` that hold at least one file, sorted.
pub(crate) fn platforms_in(unpacked: &Path) -> Vec<String> {
    let Ok(dirs) = std::fs::read_dir(unpacked.join("binaries")) else {
        return Vec::new();
    };
    let mut present: Vec<String> = dirs
        .filter_map(|d| d.ok())
        .filter(|d| {
            std::fs::read_dir(d.path())
                .map(|mut files| files.any(|f| f.is_ok_and(|f| f.path().is_file())))
                .unwrap_or(false)
        })
        .filter_map(|d| d.file_name().into_string().ok())
        .collect();
    present.sort();
    present
}

fn entry_in(platform: Option<&str>, what: &str, model_identifier: &str) -> Result<String> {
    let platform = platform.ok_or_else(|| {
        Error::from(ErrorKind::Package {
            path: PathBuf::from(model_identifier),
            message: format!(
                "no {what} for {}/{}",
                std::env::consts::OS,
                std::env::consts::ARCH
            ),
        })
    })?;
    Ok(binary_path(platform, model_identifier))
}

/// What goes into a `.fmu` besides its name.
#[derive(Debug, Clone, Copy)]
pub struct Contents<'a> {
    /// `modelDescription.xml`.
    pub xml: &'a str,
    /// The path of the binary inside the archive ([`binary_entry`], [`binary_entry_fmi3`]).
    pub binary_entry: &'a str,
    /// The shared library.
    pub binary: &'a [u8],
    /// `documentation/index.html`, when there is one.
    pub documentation: Option<&'a str>,
}

/// Writes `<out>/<id>.fmu` holding `xml` and `binary` (for this platform), under a temporary
/// name first and renamed when complete, so that no reader sees half an archive.
pub fn write_fmu(out: &Path, model_identifier: &str, xml: &str, binary: &[u8]) -> Result<PathBuf> {
    let entry = binary_entry(model_identifier)?;
    let contents = Contents {
        xml,
        binary_entry: &entry,
        binary,
        documentation: None,
    };
    write_archive(out, model_identifier, &contents)
}

/// Writes `<out>/<id>.fmu` with `contents`, as [`write_fmu`] does.
pub fn write_archive(out: &Path, model_identifier: &str, contents: &Contents) -> Result<PathBuf> {
    let archive = Archive {
        xml: contents.xml,
        binaries: &[(contents.binary_entry, contents.binary)],
        documentation: contents.documentation,
    };
    write_fmu_archive(out, model_identifier, &archive)
}

/// What goes into a `.fmu` that carries binaries for several platforms.
#[derive(Debug, Clone, Copy)]
pub struct Archive<'a> {
    /// `modelDescription.xml`.
    pub xml: &'a str,
    /// Each binary's path inside the archive (`binaries/<platform>/<id><suffix>`) and bytes.
    pub binaries: &'a [(&'a str, &'a [u8])],
    /// `documentation/index.html`, when there is one.
    pub documentation: Option<&'a str>,
}

/// Writes `<out>/<id>.fmu` holding `archive`, under a temporary name first and renamed when
/// complete, so that no reader sees half an archive.
pub fn write_fmu_archive(out: &Path, model_identifier: &str, archive: &Archive) -> Result<PathBuf> {
    let path = out.join(format!("{model_identifier}.fmu"));
    let partial = out.join(format!(".{model_identifier}.fmu.partial"));
    let failed = |what: &str, e: &dyn std::fmt::Display| {
        Error::from(ErrorKind::Package {
            path: path.clone(),
            message: format!("{what}: {e}"),
        })
    };
    std::fs::create_dir_all(out).map_err(|e| failed("cannot create the folder", &e))?;
    let file = std::fs::File::create(&partial).map_err(|e| failed("cannot create", &e))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let written = (|| -> std::result::Result<(), Box<dyn std::error::Error>> {
        zip.start_file("modelDescription.xml", options)?;
        zip.write_all(archive.xml.as_bytes())?;
        for (entry, binary) in archive.binaries {
            zip.start_file(*entry, options.unix_permissions(0o755))?;
            zip.write_all(binary)?;
        }
        if let Some(html) = archive.documentation {
            zip.start_file("documentation/index.html", options)?;
            zip.write_all(html.as_bytes())?;
        }
        zip.finish()?;
        Ok(())
    })();
    if let Err(e) = written {
        let _ = std::fs::remove_file(&partial);
        return Err(failed("cannot write", &e));
    }
    std::fs::rename(&partial, &path).map_err(|e| failed("cannot move into place", &e))?;
    Ok(path)
}

/// Where cargo put the shared library of an FMU crate built alongside the running executable:
/// `$SCHULER_LIB_DIR`, the executable's folder (`target/<profile>/`) or, for test binaries,
/// its parent, and their `deps/`. The newest wins: cargo leaves an older copy in
/// `target/<profile>/` when the crate was once built on its own, and the fresh one in `deps/`
/// when it is built as a dependency.
pub fn built_library(model_identifier: &str) -> Result<PathBuf> {
    let name = format!(
        "{}{model_identifier}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    let mut dirs = Vec::new();
    if let Some(dir) = std::env::var_os("SCHULER_LIB_DIR") {
        dirs.push(PathBuf::from(dir));
    }
    let exe = std::env::current_exe().map_err(|e| {
        Error::from(ErrorKind::Package {
            path: PathBuf::from(&name),
            message: format!("cannot locate the running executable: {e}"),
        })
    })?;
    for dir in exe.ancestors().skip(1).take(2) {
        dirs.push(dir.to_path_buf());
        dirs.push(dir.join("deps"));
    }
    dirs.iter()
        .map(|d| d.join(&name))
        .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
        .max()
        .map(|(_, p)| p)
        .ok_or_else(|| {
            Error::from(ErrorKind::Package {
                path: PathBuf::from(&name),
                message: format!(
                    "not found next to {} (build it with `cargo build --release --workspace`)",
                    exe.display()
                ),
            })
        })
}

/// The model description that a library built with Schuler's export layer generates from its
/// own variable table (`schulerModelDescriptionXml`); `None` for a library without it.
pub fn generated_model_description(library: &Path) -> Result<Option<String>> {
    generated_text(
        library,
        "schulerModelDescriptionXml",
        "its model description",
    )
}

/// The `documentation/index.html` that such a library generates (`schulerDocumentationHtml`);
/// `None` for a library without it.
pub fn generated_documentation(library: &Path) -> Result<Option<String>> {
    generated_text(library, "schulerDocumentationHtml", "its documentation")
}

/// The FMI 3.0 `modelDescription.xml` such a library generates (`schulerModelDescriptionXml3`);
/// `None` for a library without FMI 3.0 exports.
pub fn generated_model_description_fmi3(library: &Path) -> Result<Option<String>> {
    generated_text(
        library,
        "schulerModelDescriptionXml3",
        "its FMI 3.0 model description",
    )
}

/// Calls the library's `symbol(buffer, capacity) -> length`, the Schuler extensions that hand
/// out a generated text; `None` when the library does not export it.
fn generated_text(library: &Path, symbol: &str, what: &str) -> Result<Option<String>> {
    type TextFn = unsafe extern "C" fn(*mut std::ffi::c_char, usize) -> usize;
    let failed = |message: String| {
        Error::from(ErrorKind::Package {
            path: library.to_owned(),
            message,
        })
    };
    // SAFETY: loading runs the library's initializers; our FMU crates have none beyond Rust's.
    let lib = unsafe { libloading::Library::new(library) }
        .map_err(|e| failed(format!("cannot load: {e}")))?;
    // SAFETY: the symbol, when present, has the signature exported by `fmi2_export::export_fmu!`.
    let text = match unsafe { lib.get::<TextFn>(symbol.as_bytes()) } {
        Ok(f) => f,
        Err(_) => return Ok(None),
    };
    // SAFETY: a NULL buffer asks for the length only.
    let len = unsafe { text(std::ptr::null_mut(), 0) };
    if len == 0 {
        return Err(failed(format!("could not generate {what}")));
    }
    let mut buf = vec![0u8; len + 1];
    // SAFETY: `buf` holds len + 1 bytes, room for the text and its NUL.
    unsafe { text(buf.as_mut_ptr() as *mut std::ffi::c_char, buf.len()) };
    buf.truncate(len);
    String::from_utf8(buf)
        .map(Some)
        .map_err(|_| failed(format!("{what} is not UTF-8")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping_entry_names_are_refused() {
        for bad in ["../x", "a/../../x", "/etc/passwd", "..\\x", "C:\\x"] {
            assert!(
                matches!(checked_entry_name(bad), Err(ArchiveError::Escapes(_))),
                "{bad}"
            );
        }
        for ok in [
            "modelDescription.xml",
            "binaries/linux64/a.so",
            "resources/a..b",
        ] {
            assert!(checked_entry_name(ok).is_ok(), "{ok}");
        }
    }
}
