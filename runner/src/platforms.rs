//! The platforms `schuler export --platforms` builds FMU binaries for: one table of their FMI
//! 2.0 and 3.0 folder names, Rust targets and library file names; the check that a platform's
//! toolchain is installed (naming what is missing and how to install it), done for every
//! platform before anything is built; and the cross build, with cargo in Schuler's source tree.
//!
//! Linux is built with `cargo zigbuild` for glibc 2.17 (manylinux2014), macOS with `cargo
//! zigbuild` too, Windows with the MinGW-w64 linker and a static C runtime, so that the DLLs
//! import system DLLs only. Knows cargo and the toolchains; not what an FMU holds.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{Context, Result, bail};

/// How a platform's libraries are linked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Linker {
    /// `cargo zigbuild --target <target><suffix>` (`.2.17`: the glibc version to link against).
    Zig(&'static str),
    /// `cargo build` with `x86_64-w64-mingw32-gcc` and `+crt-static`.
    MinGw,
}

/// One platform an FMU can carry a binary for.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The FMI 2.0 folder under `binaries/`, and the name `--platforms` takes.
    pub name: &'static str,
    /// The FMI 3.0 folder (`<arch>-<os>`).
    pub fmi3: &'static str,
    /// What runs it, for the FMU's documentation and the distribution's README.
    pub what: &'static str,
    /// The Rust target triple.
    pub target: &'static str,
    linker: Linker,
    /// The library's file name is `<prefix><id><suffix>`.
    prefix: &'static str,
    suffix: &'static str,
}

/// Every platform, in the order FMUs list them.
pub const PLATFORMS: &[Platform] = &[
    Platform {
        name: "linux64",
        fmi3: "x86_64-linux",
        what: "Linux on x86_64 with glibc 2.17 or newer (RHEL/CentOS 7, Debian 8, Ubuntu 14.04 and later)",
        target: "x86_64-unknown-linux-gnu",
        linker: Linker::Zig(".2.17"),
        prefix: "lib",
        suffix: ".so",
    },
    Platform {
        name: "win64",
        fmi3: "x86_64-windows",
        what: "Windows on x86_64 (Windows 10 or later); imports system DLLs only",
        target: "x86_64-pc-windows-gnu",
        linker: Linker::MinGw,
        prefix: "",
        suffix: ".dll",
    },
    Platform {
        name: "darwin64",
        fmi3: "x86_64-darwin",
        what: "macOS on x86_64 (Intel); built with cargo zigbuild and checked structurally, not run on a Mac",
        target: "x86_64-apple-darwin",
        linker: Linker::Zig(""),
        prefix: "lib",
        suffix: ".dylib",
    },
    Platform {
        name: "aarch64-darwin",
        fmi3: "aarch64-darwin",
        what: "macOS on Apple silicon (aarch64); built with cargo zigbuild and checked structurally, not run on a Mac",
        target: "aarch64-apple-darwin",
        linker: Linker::Zig(""),
        prefix: "lib",
        suffix: ".dylib",
    },
];

impl Platform {
    /// The library cargo writes for an FMU crate whose library is `id`.
    pub fn library_name(&self, id: &str) -> String {
        format!("{}{id}{}", self.prefix, self.suffix)
    }

    /// The binary's path inside an FMU of `fmi_version` 2 or 3.
    pub fn entry(&self, fmi_version: u8, id: &str) -> String {
        let folder = if fmi_version == 3 {
            self.fmi3
        } else {
            self.name
        };
        format!("binaries/{folder}/{id}{}", self.suffix)
    }
}

/// The platforms of a `--platforms` list (`linux64,win64`, or `all`), in table order, each
/// once; an unknown name is refused with the valid ones.
pub fn parse_list(text: &str) -> Result<Vec<&'static Platform>> {
    let mut wanted = Vec::new();
    for name in text.split(',').map(str::trim) {
        if name == "all" {
            wanted.extend(PLATFORMS.iter());
            continue;
        }
        match PLATFORMS.iter().find(|p| p.name == name) {
            Some(p) => wanted.push(p),
            None => bail!(
                "unknown platform {name:?} in --platforms {text:?}: the platforms are {}, or all",
                names(PLATFORMS.iter())
            ),
        }
    }
    Ok(PLATFORMS.iter().filter(|p| wanted.contains(p)).collect())
}

fn names<'a>(platforms: impl Iterator<Item = &'a Platform>) -> String {
    platforms.map(|p| p.name).collect::<Vec<_>>().join(", ")
}

/// Schuler's source tree, where cargo builds the FMU crates: the workspace this `schuler` was
/// built from.
pub fn source_tree() -> Result<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    if !root.join("Cargo.toml").is_file() || !root.join("fmu-truth").is_dir() {
        bail!(
            "--platforms builds the FMU libraries from Schuler's source tree, which this schuler \
             was built in ({}) but is no longer there; run it from a source checkout \
             (`cargo run --release -p runner -- export --platforms ...`)",
            root.display()
        );
    }
    Ok(root)
}

/// What the build of every platform needs, found; or one error naming each missing piece and
/// how to install it. Checked before anything is built.
pub struct Toolchains {
    cargo: OsString,
    clang_include: PathBuf,
    zig_lib: Option<PathBuf>,
}

/// Runs `program args` quietly; its stdout when it succeeds.
fn output_of(program: impl AsRef<std::ffi::OsStr>, args: &[&str]) -> Option<String> {
    let out = Command::new(program)
        .args(args)
        .stdin(Stdio::null())
        .stderr(Stdio::null())
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The newest clang's own headers (`/usr/lib/llvm-N/lib/clang/V/include`), which bindgen needs
/// for a target other than the host's.
fn clang_include() -> Option<PathBuf> {
    let mut found: Vec<(Vec<u32>, PathBuf)> = Vec::new();
    for llvm in std::fs::read_dir("/usr/lib").ok()?.flatten() {
        let name = llvm.file_name().to_string_lossy().into_owned();
        if !name.starts_with("llvm-") {
            continue;
        }
        let Ok(versions) = std::fs::read_dir(llvm.path().join("lib/clang")) else {
            continue;
        };
        for v in versions.flatten() {
            let include = v.path().join("include");
            let key = v
                .file_name()
                .to_string_lossy()
                .split('.')
                .map(|n| n.parse().unwrap_or(0))
                .collect();
            if include.join("stddef.h").is_file() {
                found.push((key, include));
            }
        }
    }
    found.into_iter().max().map(|(_, p)| p)
}

/// zig's library folder (its libc headers), from `zig env` or, as cargo-zigbuild does when
/// no zig is on `PATH`, `python3 -m ziglang env`.
fn zig_lib() -> Option<PathBuf> {
    let env =
        output_of("zig", &["env"]).or_else(|| output_of("python3", &["-m", "ziglang", "env"]))?;
    // `.zig_exe = "/…/zig",` (zig 0.14 and later) or `"zig_exe": "/…/zig",` (JSON, before).
    let after = &env[env.find("zig_exe")? + "zig_exe".len()..];
    let start = after.find('"')? + 1;
    let end = start + after[start..].find('"')?;
    let lib = Path::new(&after[start..end]).parent()?.join("lib");
    lib.join("libc/include").is_dir().then_some(lib)
}

/// Whether the standard library of a Rust target is installed.
fn rust_target_installed(target: &str) -> bool {
    output_of("rustc", &["--print", "target-libdir", "--target", target])
        .map(|dir| {
            std::fs::read_dir(dir.trim())
                .map(|mut d| {
                    d.any(|f| {
                        f.is_ok_and(|f| f.file_name().to_string_lossy().starts_with("libstd-"))
                    })
                })
                .unwrap_or(false)
        })
        .unwrap_or(false)
}

/// Finds the toolchains of `platforms`; every missing piece is named with its install command.
pub fn check(platforms: &[&Platform]) -> Result<Toolchains> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut missing = Vec::new();
    let clang_include = clang_include();
    if clang_include.is_none() {
        missing.push(
            "all platforms: clang's headers for bindgen (/usr/lib/llvm-*/lib/clang/*/include): \
             apt-get install libclang-dev"
                .to_owned(),
        );
    }
    let zig_platforms: Vec<&str> = platforms
        .iter()
        .filter(|p| matches!(p.linker, Linker::Zig(_)))
        .map(|p| p.name)
        .collect();
    let mut zig_lib_dir = None;
    if !zig_platforms.is_empty() {
        let on = zig_platforms.join(", ");
        if output_of(&cargo, &["zigbuild", "--help"]).is_none() {
            missing.push(format!(
                "{on}: cargo-zigbuild: cargo install --locked cargo-zigbuild"
            ));
        }
        zig_lib_dir = zig_lib();
        if zig_lib_dir.is_none() {
            missing.push(format!(
                "{on}: zig (cargo-zigbuild links with it): the Python package ziglang \
                 (pip install ziglang, in the python3 on PATH) or zig on PATH"
            ));
        }
    }
    for p in platforms {
        if !rust_target_installed(p.target) {
            missing.push(format!(
                "{}: the Rust target {}: rustup target add {}",
                p.name, p.target, p.target
            ));
        }
        if p.linker == Linker::MinGw
            && output_of("x86_64-w64-mingw32-gcc", &["--version"]).is_none()
        {
            missing.push(format!(
                "{}: the MinGW-w64 linker x86_64-w64-mingw32-gcc: apt-get install gcc-mingw-w64-x86-64",
                p.name
            ));
        }
    }
    if !missing.is_empty() {
        bail!(
            "cannot build for --platforms {}; missing:\n  {}",
            names(platforms.iter().copied()),
            missing.join("\n  ")
        );
    }
    Ok(Toolchains {
        cargo,
        clang_include: clang_include.unwrap_or_default(),
        zig_lib: zig_lib_dir,
    })
}

impl Toolchains {
    /// Builds the FMU crates `packages` (`fmu-truth`, ...) for `platform` in release in the
    /// source tree `source`; returns the folder holding their libraries.
    pub fn build(
        &self,
        platform: &Platform,
        packages: &[String],
        source: &Path,
    ) -> Result<PathBuf> {
        let mut cmd = Command::new(&self.cargo);
        let include = self.clang_include.display();
        // bindgen (fmi-sys's FMI type bindings) needs clang's headers for a foreign target,
        // and a libc's: the host's for Linux (the bindings are of types alone), zig's macOS
        // headers for macOS, and MinGW's own (found by clang) for Windows.
        let libc = match platform.linker {
            Linker::Zig("") => match &self.zig_lib {
                Some(lib) => format!(" -I{}", lib.join("libc/include/any-darwin-any").display()),
                None => String::new(),
            },
            Linker::Zig(_) => format!(
                " -I/usr/include/{}-linux-gnu -I/usr/include",
                std::env::consts::ARCH
            ),
            Linker::MinGw => String::new(),
        };
        cmd.env(
            format!("BINDGEN_EXTRA_CLANG_ARGS_{}", platform.target),
            format!("-I{include}{libc}"),
        );
        match platform.linker {
            Linker::Zig(glibc) => {
                cmd.args(["zigbuild", "--release", "--target"]);
                cmd.arg(format!("{}{glibc}", platform.target));
            }
            Linker::MinGw => {
                let var = platform.target.to_uppercase().replace('-', "_");
                cmd.env(
                    format!("CARGO_TARGET_{var}_LINKER"),
                    "x86_64-w64-mingw32-gcc",
                );
                cmd.env(
                    format!("CARGO_TARGET_{var}_RUSTFLAGS"),
                    "-C target-feature=+crt-static",
                );
                cmd.args(["build", "--release", "--target", platform.target]);
            }
        }
        for p in packages {
            cmd.args(["-p", p]);
        }
        cmd.current_dir(source)
            .stdin(Stdio::null())
            .stdout(Stdio::from(std::io::stderr()));
        eprintln!(
            "building the FMU libraries for {} ({})",
            platform.name, platform.target
        );
        let status = cmd
            .status()
            .with_context(|| format!("cannot run {}", self.cargo.to_string_lossy()))?;
        if !status.success() {
            bail!(
                "the build for {} ({}) failed ({status}); cargo's messages are above",
                platform.name,
                platform.target
            );
        }
        let target_dir = std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .map(|d| if d.is_absolute() { d } else { source.join(d) })
            .unwrap_or_else(|| source.join("target"));
        Ok(target_dir.join(platform.target).join("release"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_are_read_in_table_order_each_platform_once() {
        let names =
            |l: &str| -> Vec<&str> { parse_list(l).unwrap().iter().map(|p| p.name).collect() };
        assert_eq!(
            names("all"),
            ["linux64", "win64", "darwin64", "aarch64-darwin"]
        );
        assert_eq!(names("win64, linux64,win64"), ["linux64", "win64"]);
        let e = parse_list("linux64,win32").unwrap_err().to_string();
        assert!(
            e.contains("\"win32\"") && e.contains("aarch64-darwin, or all"),
            "{e}"
        );
    }

    #[test]
    fn entries_use_each_versions_folder_names() {
        let win = &PLATFORMS[1];
        assert_eq!(win.entry(2, "ins"), "binaries/win64/ins.dll");
        assert_eq!(win.entry(3, "ins"), "binaries/x86_64-windows/ins.dll");
        assert_eq!(win.library_name("ins"), "ins.dll");
        assert_eq!(
            PLATFORMS[3].entry(2, "truth"),
            "binaries/aarch64-darwin/truth.dylib"
        );
        assert_eq!(PLATFORMS[0].library_name("truth"), "libtruth.so");
    }
}
