//! `schuler export`: one `.fmu` per FMU crate, each holding the model description that its own
//! binary generates from its variable table, and that binary under `binaries/linux64/`.

use std::ffi::c_char;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};

/// The FMUs Schuler ships, by modelIdentifier.
pub const FMUS: &[&str] = &["truth", "ins"];
/// FMUs that exist to test the export layer.
pub const TEST_FMUS: &[&str] = &["decay"];

/// The platform folder of FMI 2.0 (§2.4) for the machine we build on.
pub fn platform_folder() -> Result<&'static str> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64" | "aarch64") => Ok("linux64"),
        ("linux", "x86") => Ok("linux32"),
        ("windows", "x86_64") => Ok("win64"),
        ("macos", _) => Ok("darwin64"),
        (os, arch) => bail!("no FMI 2.0 platform folder for {os}/{arch}"),
    }
}

fn library_file_name(identifier: &str) -> String {
    format!(
        "{}{identifier}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    )
}

/// Where cargo put the shared library of an FMU crate built alongside this executable: the
/// executable's folder (`target/<profile>/`) or, for test binaries, its parent.
pub fn find_library(identifier: &str) -> Result<PathBuf> {
    let name = library_file_name(identifier);
    let mut dirs = Vec::new();
    if let Some(dir) = std::env::var_os("SCHULER_LIB_DIR") {
        dirs.push(PathBuf::from(dir));
    }
    let exe = std::env::current_exe().context("cannot locate the running executable")?;
    for dir in exe.ancestors().skip(1).take(2) {
        dirs.push(dir.to_path_buf());
        dirs.push(dir.join("deps"));
    }
    // The newest one: cargo leaves an older copy in `target/<profile>/` when the crate was once
    // built on its own, and the fresh one in `deps/` when it is built as a dependency.
    dirs.iter()
        .map(|d| d.join(&name))
        .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
        .max()
        .map(|(_, p)| p)
        .ok_or_else(|| {
            anyhow!(
                "{name} not found next to {} (build it with `cargo build --release --workspace`)",
                exe.display()
            )
        })
}

/// The XML the library generates from its own variable table, or `None` when the crate does not
/// export an FMU (yet).
pub fn model_description_of(library: &Path) -> Result<Option<String>> {
    type DescribeFn = unsafe extern "C" fn(*mut c_char, usize) -> usize;
    // SAFETY: loading runs the library's initializers; our FMU crates have none beyond Rust's.
    let lib = unsafe { libloading::Library::new(library) }
        .with_context(|| format!("cannot load {}", library.display()))?;
    // SAFETY: the symbol, when present, has the signature exported by `fmi2_export::export_fmu!`.
    let describe = match unsafe { lib.get::<DescribeFn>(b"schulerModelDescriptionXml\0") } {
        Ok(f) => f,
        Err(_) => return Ok(None),
    };
    // SAFETY: a NULL buffer asks for the length only.
    let len = unsafe { describe(std::ptr::null_mut(), 0) };
    if len == 0 {
        bail!(
            "{} could not generate its model description",
            library.display()
        );
    }
    let mut buf = vec![0u8; len + 1];
    // SAFETY: `buf` holds len + 1 bytes, room for the XML and its NUL.
    unsafe { describe(buf.as_mut_ptr() as *mut c_char, buf.len()) };
    buf.truncate(len);
    Ok(Some(
        String::from_utf8(buf).context("model description is not UTF-8")?,
    ))
}

/// Writes `<out>/<identifier>.fmu` from the built library; `None` when the crate is no FMU yet.
pub fn export(identifier: &str, out: &Path) -> Result<Option<PathBuf>> {
    let library = find_library(identifier)?;
    let Some(xml) = model_description_of(&library)? else {
        return Ok(None);
    };
    let binary =
        std::fs::read(&library).with_context(|| format!("cannot read {}", library.display()))?;
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let path = out.join(format!("{identifier}.fmu"));
    let partial = out.join(format!(".{identifier}.fmu.partial"));
    let file = std::fs::File::create(&partial)
        .with_context(|| format!("cannot create {}", partial.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(xml.as_bytes())?;
    let binary_path = format!(
        "binaries/{}/{}{}",
        platform_folder()?,
        identifier,
        std::env::consts::DLL_SUFFIX
    );
    zip.start_file(binary_path, options.unix_permissions(0o755))?;
    zip.write_all(&binary)?;
    zip.finish()?;
    std::fs::rename(&partial, &path)
        .with_context(|| format!("cannot move {} into place", path.display()))?;
    Ok(Some(path))
}

/// Exports every FMU (and the test FMUs when asked); returns the files written.
pub fn export_all(out: &Path, with_test_fmus: bool) -> Result<Vec<PathBuf>> {
    let mut ids: Vec<&str> = FMUS.to_vec();
    if with_test_fmus {
        ids.extend_from_slice(TEST_FMUS);
    }
    let mut written = Vec::new();
    for id in ids {
        if let Some(p) = export(id, out)? {
            written.push(p);
        }
    }
    Ok(written)
}
