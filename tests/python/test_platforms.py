"""The FMUs of `schuler export --platforms all` (tests/portable, in target/fmu-portable) and of
`schuler export --dist`: every platform's binary in both FMI versions' folders; Windows DLLs
importing system DLLs only and macOS dylibs depending on libSystem only, each exporting the
same FMI functions as the Linux library; and the Windows binaries flown for real under Wine
by a Windows build of the engine's example `fly_record`, against the Linux flight.
"""

import hashlib
import os
import pathlib
import re
import shutil
import subprocess
import sys
import zipfile

import pytest

from conftest import ROOT, _path

FMUS = ("truth", "ins", "motion", "gnss", "decay")
FMI2 = {"linux64": "so", "win64": "dll", "darwin64": "dylib", "aarch64-darwin": "dylib"}
FMI3 = {"x86_64-linux": "so", "x86_64-windows": "dll", "x86_64-darwin": "dylib",
        "aarch64-darwin": "dylib"}
# What a Windows 10 system has: the DLLs of the OS and its C runtime. Nothing of MinGW's.
SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
               "advapi32.dll", "bcrypt.dll", "bcryptprimitives.dll", "api-ms-win-core-synch-l1-2-0.dll"}
WIN_TARGET = "x86_64-pc-windows-gnu"


@pytest.fixture(scope="session")
def portable_dir():
    d = _path("SCHULER_PORTABLE_FMU_DIR", "target/fmu-portable")
    assert (d / "truth.fmu").is_file(), f"run tests/portable {d} first"
    return d


def binary(fmu, entry, tmp_path):
    with zipfile.ZipFile(fmu) as z:
        out = tmp_path / pathlib.Path(fmu).stem / entry
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_bytes(z.read(entry))
    return out


def fmi_exports_elf(so):
    dump = subprocess.run(["objdump", "-T", str(so)], check=True, capture_output=True, text=True)
    return {line.split()[-1] for line in dump.stdout.splitlines()
            if " .text" in line and re.search(r"\sfmi[23]\w+$", line)}


def pe(dll):
    dump = subprocess.run(["objdump", "-p", str(dll)], check=True, capture_output=True, text=True).stdout
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", dump)}
    table = dump.split("[Ordinal/Name Pointer] Table", 1)[-1]
    exports = set(re.findall(r"\]\s+(fmi[23]\w+)", table))
    return dump, imports, exports


def llvm_tool(name):
    found = shutil.which(name) or sorted(pathlib.Path("/usr/lib").glob(f"llvm-*/bin/{name}"))
    return str(found[-1] if isinstance(found, list) else found) if found else None


@pytest.mark.parametrize("name", FMUS)
def test_every_fmu_holds_every_platform_in_both_versions_folders(portable_dir, name, fmpy_validates):
    for fmu, folders in ((portable_dir / f"{name}.fmu", FMI2), (portable_dir / f"fmi3/{name}.fmu", FMI3)):
        with zipfile.ZipFile(fmu) as z:
            binaries = sorted(n for n in z.namelist() if n.startswith("binaries/"))
            html = z.read("documentation/index.html").decode()
        assert binaries == sorted(f"binaries/{f}/{name}.{ext}" for f, ext in folders.items())
        for entry in binaries:
            assert f"<li><code>{entry}</code>: " in html, entry
        fmpy_validates(fmu)


def test_info_lists_the_binaries_and_marks_the_one_this_machine_loads(schuler, portable_dir, fmu_dir):
    for fmu, expected in (
        (portable_dir / "ins.fmu", "aarch64-darwin, darwin64, linux64 (this machine), win64"),
        (portable_dir / "fmi3/ins.fmu", "aarch64-darwin, x86_64-darwin, x86_64-linux (this machine), x86_64-windows"),
        (fmu_dir / "ins.fmu", "linux64 (this machine)"),
    ):
        r = schuler("info", fmu)
        assert r.returncode == 0, r.stderr
        assert f"\nBinaries       {expected}\n" in r.stdout, r.stdout[:400]


@pytest.mark.parametrize("name", FMUS)
def test_windows_dlls_import_system_dlls_only_and_export_the_fmi_functions(portable_dir, name, tmp_path):
    linux = fmi_exports_elf(binary(portable_dir / f"{name}.fmu", f"binaries/linux64/{name}.so", tmp_path))
    assert {"fmi2Instantiate", "fmi2DoStep", "fmi3InstantiateCoSimulation", "fmi3DoStep"} <= linux
    for fmu, entry in ((f"{name}.fmu", f"binaries/win64/{name}.dll"),
                       (f"fmi3/{name}.fmu", f"binaries/x86_64-windows/{name}.dll")):
        dump, imports, exports = pe(binary(portable_dir / fmu, entry, tmp_path))
        assert "file format pei-x86-64" in dump
        print(f"{entry}: imports {sorted(imports)}; exports {len(exports)} FMI functions "
              f"({sum(e.startswith('fmi2') for e in exports)} fmi2, {sum(e.startswith('fmi3') for e in exports)} fmi3)")
        assert imports <= SYSTEM_DLLS, sorted(imports - SYSTEM_DLLS)
        assert exports == linux, sorted(exports ^ linux)


@pytest.mark.parametrize("name", FMUS)
@pytest.mark.parametrize("folder,arch", [("darwin64", "X86_64"), ("aarch64-darwin", "ARM64")])
def test_macos_dylibs_depend_on_libsystem_only_and_export_the_fmi_functions(
        portable_dir, name, folder, arch, tmp_path):
    objdump, nm = llvm_tool("llvm-objdump"), llvm_tool("llvm-nm")
    if objdump is None or nm is None:
        pytest.skip("llvm-objdump and llvm-nm are missing (Debian's llvm package has them)")
    linux = fmi_exports_elf(binary(portable_dir / f"{name}.fmu", f"binaries/linux64/{name}.so", tmp_path))
    dylib = binary(portable_dir / f"{name}.fmu", f"binaries/{folder}/{name}.dylib", tmp_path)
    header = subprocess.run([objdump, "--macho", "--private-headers", str(dylib)],
                            check=True, capture_output=True, text=True).stdout
    assert re.search(rf"MH_MAGIC_64\s+{arch}\s+\S+\s+\S+\s+DYLIB", header), header[:400]
    commands = re.findall(r"^\s+cmd (\w+)\n(?:\s+cmdsize \d+\n)?(?:\s+name (\S+))?", header, re.M)
    libs = [name for cmd, name in commands if cmd in ("LC_LOAD_DYLIB", "LC_LOAD_WEAK_DYLIB",
                                                       "LC_REEXPORT_DYLIB", "LC_LAZY_LOAD_DYLIB")]
    assert libs == ["/usr/lib/libSystem.B.dylib"], libs
    if arch == "ARM64":
        # Apple silicon loads only signed code: the linker's ad-hoc signature must be there.
        assert "LC_CODE_SIGNATURE" in [cmd for cmd, _ in commands]
    symbols = subprocess.run([nm, "--extern-only", "--defined-only", "--just-symbol-name", str(dylib)],
                             check=True, capture_output=True, text=True).stdout.split()
    exports = {s[1:] for s in symbols if re.fullmatch(r"_fmi[23]\w+", s)}
    print(f"{folder}/{name}.dylib: {arch} MH_DYLIB, links {libs}; exports {len(exports)} FMI functions")
    assert exports == linux, sorted(exports ^ linux)


def test_dist_writes_the_set_to_hand_out(schuler_bin, portable_dir, tmp_path, fmpy_validates):
    dist = tmp_path / "dist"
    # zig is the venv's ziglang, which cargo-zigbuild runs as `python3 -m ziglang`.
    env = dict(os.environ, PATH=f"{pathlib.Path(sys.executable).parent}:{os.environ['PATH']}")
    r = subprocess.run([str(schuler_bin), "export", "--dist", str(dist)], env=env,
                       capture_output=True, text=True, timeout=3600)
    assert r.returncode == 0, r.stderr[-3000:]
    # (.schuler.lock is schuler's lock of the folder against a second writer.)
    names = sorted(str(p.relative_to(dist)) for p in dist.rglob("*")
                   if p.is_file() and p.name != ".schuler.lock")
    shipped = ("truth", "ins", "motion", "gnss")
    assert names == sorted([*(f"{n}.fmu" for n in shipped), *(f"fmi3/{n}.fmu" for n in shipped),
                            "flight.ssp", "README.txt", "SHA256SUMS"])
    sums = dict(reversed(line.split("  ", 1)) for line in (dist / "SHA256SUMS").read_text().splitlines())
    assert sorted(sums) == sorted(n for n in names if n != "SHA256SUMS")
    for rel, digest in sums.items():
        assert hashlib.sha256((dist / rel).read_bytes()).hexdigest() == digest, rel
    readme = (dist / "README.txt").read_text()
    for folder, tuple_ in zip(FMI2, FMI3):
        assert f"{folder}" in readme and f"(FMI 3.0: {tuple_})" in readme
    assert "not been run on a Mac" in readme
    for n in shipped:
        # The same binaries, description and documentation as the FMUs of --platforms all.
        for rel in (f"{n}.fmu", f"fmi3/{n}.fmu"):
            with zipfile.ZipFile(dist / rel) as a, zipfile.ZipFile(portable_dir / rel) as b:
                assert sorted(a.namelist()) == sorted(b.namelist())
                for entry in a.namelist():
                    assert a.read(entry) == b.read(entry), (rel, entry)
            fmpy_validates(dist / rel)
            assert f"  {rel:<16} FMI " in readme


# --- Windows, run for real under Wine -----------------------------------------------------

def clang_include():
    found = sorted(pathlib.Path("/usr/lib").glob("llvm-*/lib/clang/*/include/stddef.h"))
    return found[-1].parent if found else None


def windows_toolchain():
    """None when the Windows example can be built and run here, else why not."""
    if shutil.which("wine") is None:
        return "wine is not installed (apt-get install wine64; .ci/run installs it)"
    if shutil.which("x86_64-w64-mingw32-gcc") is None:
        return "x86_64-w64-mingw32-gcc is missing (apt-get install gcc-mingw-w64-x86-64)"
    libdir = subprocess.run(["rustc", "--print", "target-libdir", "--target", WIN_TARGET],
                            capture_output=True, text=True).stdout.strip()
    if not libdir or not any(pathlib.Path(libdir).glob("libstd-*")):
        return f"the Rust target {WIN_TARGET} is missing (rustup target add {WIN_TARGET})"
    if clang_include() is None:
        return "clang's headers are missing (apt-get install libclang-dev)"
    return None


def build_example(target=None):
    """cargo builds cosim's example fly_record (for `target`, as schuler export builds the
    Windows FMUs: MinGW-w64 linker, static C runtime); returns the executable."""
    env = dict(os.environ)
    cmd = ["cargo", "build", "--release", "-p", "cosim", "--example", "fly_record"]
    if target:
        var = target.upper().replace("-", "_")
        env[f"CARGO_TARGET_{var}_LINKER"] = "x86_64-w64-mingw32-gcc"
        env[f"CARGO_TARGET_{var}_RUSTFLAGS"] = "-C target-feature=+crt-static"
        env[f"BINDGEN_EXTRA_CLANG_ARGS_{target}"] = f"-I{clang_include()}"
        cmd += ["--target", target]
    r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=3600)
    assert r.returncode == 0, r.stderr[-3000:]
    folder = ROOT / "target" / (target or "") / "release" / "examples"
    return folder / ("fly_record.exe" if target else "fly_record")


def number(text):
    return {"true": 1.0, "false": 0.0}.get(text) if text in ("true", "false") else float(text)


def table(text):
    lines = text.splitlines()
    return lines[0].split(","), [[number(x) for x in line.split(",")] for line in lines[1:]]


def test_the_windows_binaries_fly_under_wine_as_the_linux_ones(portable_dir, tmp_path):
    why = windows_toolchain()
    if why:
        pytest.skip(why)
    exe = build_example(WIN_TARGET)
    run_dir = tmp_path / "win"
    run_dir.mkdir()
    shutil.copy(exe, run_dir / exe.name)
    # Wine 8 has no bcryptprimitives.dll (Rust's std imports ProcessPrng from it): a stand-in
    # beside the executable, found before the system's.
    subprocess.run(["x86_64-w64-mingw32-gcc", "-shared", "-O2", "-o", str(run_dir / "bcryptprimitives.dll"),
                    str(ROOT / "tests/wine/bcryptprimitives.c"), "-ladvapi32"], check=True)
    prefix = ROOT / "target/wine-prefix"
    prefix.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    win = subprocess.run(["wine", str(run_dir / exe.name), f"Z:{portable_dir}".replace("/", "\\"), "600"],
                         cwd=run_dir, env=env, capture_output=True, text=True, timeout=1800)
    assert win.returncode == 0, win.stderr[-3000:]
    native = subprocess.run([str(build_example()), str(portable_dir), "600"],
                            capture_output=True, text=True, timeout=600)
    assert native.returncode == 0, native.stderr
    (tmp_path / "windows.csv").write_text(win.stdout)
    (tmp_path / "linux.csv").write_text(native.stdout)
    head_w, rows_w = table(win.stdout.replace("\r\n", "\n"))
    head_l, rows_l = table(native.stdout)
    assert head_w == head_l
    assert len(rows_l) == len(rows_w) == 601
    assert rows_l[-1][0] == 600.0
    n = len(head_l)
    same = sum(a == b for rw, rl in zip(rows_w, rows_l) for a, b in zip(rw, rl))
    # Each column's largest difference, absolute and relative to the column's largest value.
    worst = {}
    for j in range(n):
        diff = max(abs(rw[j] - rl[j]) for rw, rl in zip(rows_w, rows_l))
        scale = max(abs(r[j]) for r in rows_l)
        worst[head_l[j]] = (diff / scale if scale else diff, diff, scale)
    ranked = sorted(worst.items(), key=lambda kv: kv[1][0], reverse=True)
    identical = [name for name, (_, diff, _) in worst.items() if diff == 0]
    positions = {f"{i}.{v}": worst[f"{i}.{v}"] for i in ("truth", "gnss", "ins") for v in ("lat", "lon", "alt")}
    print(f"Wine vs Linux, 600 s: {same}/{len(rows_l) * n} values and {len(identical)}/{n} columns "
          f"bit-identical; positions (lat, lon, alt of truth, gnss, ins) within "
          f"{max(w[0] for w in positions.values()):.3g} relative; largest differences relative "
          f"to the column's scale (absolute, scale): "
          + "; ".join(f"{name} {rel:.3g} ({diff:.3g}, {scale:.3g})" for name, (rel, diff, scale) in ranked[:6]))
    # Not the same bits: the DLLs call msvcrt.dll's atan2, cos, exp, log, log10, pow, sin, tan,
    # fmod and _hypot (Wine's own under Wine) where the Linux library calls glibc's libm, and
    # their last bits differ. Those differences (~1e-16 relative) start at the truth's IMU
    # signals at t = 0 and pass through the INS's integration and its Kalman filter over
    # 60 000 steps. The trajectory stays within the 1e-12 relative: every position.
    assert len(positions) == 9
    assert all(rel <= 1e-12 for rel, _, _ in positions.values()), positions
    # Every other output within 1e-8 of its column's scale (the filter's statistics, NEES and
    # the position covariances, are the most sensitive: a few 1e-9), or 1e-15 absolute for
    # the motion platform's outputs that are themselves round-off (surge: 1e-11 m at most).
    for name, (rel, diff, scale) in worst.items():
        assert diff <= max(1e-8 * scale, 1e-15), (name, rel, diff, scale)
