"""The portable FMUs of `tests/portable` (`schuler export --platforms all`: Linux by cargo zigbuild
for glibc 2.17, beside the Windows and macOS binaries that test_platforms.py checks; in
target/fmu-portable):
no symbol version above GLIBC_2.17 in any packaged shared object, they fly bit-identically to
the native FMUs, and they load and step in a Debian 11 (glibc 2.31) root filesystem made by
debootstrap, with that system's own python3.
"""

import os
import pathlib
import re
import shutil
import subprocess
import zipfile

import pytest

from conftest import ROOT, _path

FMUS = ("truth", "ins", "decay")
GLIBC = re.compile(r"GLIBC_(\d+)\.(\d+)(?:\.(\d+))?")
# Where `.ci/run` (or this test) debootstraps Debian 11 once; reused by later runs.
OLD_ROOT = pathlib.Path(os.environ.get("SCHULER_OLD_ROOT", "/var/cache/schuler/bullseye"))


@pytest.fixture(scope="session")
def portable_dir():
    d = _path("SCHULER_PORTABLE_FMU_DIR", "target/fmu-portable")
    assert (d / "truth.fmu").is_file(), f"run tests/portable {d} first"
    return d


def shared_object(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as z:
        (entry,) = [n for n in z.namelist()
                    if n.startswith(("binaries/linux64/", "binaries/x86_64-linux/"))]
        out = tmp_path / pathlib.Path(entry).name
        out.write_bytes(z.read(entry))
    return out


def glibc_versions(so):
    dump = subprocess.run(["objdump", "-T", str(so)], check=True, capture_output=True, text=True)
    return {tuple(int(x or 0) for x in m.groups()) for m in GLIBC.finditer(dump.stdout)}


@pytest.mark.parametrize("name", FMUS + tuple(f"fmi3/{n}" for n in FMUS))
def test_no_packaged_shared_object_needs_more_than_glibc_2_17(portable_dir, name, tmp_path):
    versions = glibc_versions(shared_object(portable_dir / f"{name}.fmu", tmp_path))
    assert versions, "links no versioned glibc symbol at all?"
    newest = max(versions)
    print(f"{name}: newest GLIBC symbol version {'.'.join(map(str, newest))}")
    assert newest <= (2, 17, 0), sorted(versions)


def without_platforms(html):
    """The documentation page without its list of the binaries, which differ by design."""
    start = html.index(b"<h2>Platforms</h2>")
    return html[:start] + html[html.index(b"</ul>\n", start) + len(b"</ul>\n"):]


def test_the_portable_fmus_hold_the_same_description_and_documentation(portable_dir, fmu_dir):
    for name in FMUS:
        for rel in (f"{name}.fmu", f"fmi3/{name}.fmu"):
            with zipfile.ZipFile(portable_dir / rel) as p, zipfile.ZipFile(fmu_dir / rel) as n:
                assert p.read("modelDescription.xml") == n.read("modelDescription.xml"), rel
                html = (p.read("documentation/index.html"), n.read("documentation/index.html"))
                assert without_platforms(html[0]) == without_platforms(html[1]), rel
                assert html[0].count(b"<li><code>binaries/") == 4, rel
                assert html[1].count(b"<li><code>binaries/") == 1, rel


def scenario(tmp_path, fmus):
    s = tmp_path / f"flight-{fmus.name}.toml"
    s.write_text(
        'name = "portable"\nstop_time = 300\noutput_interval = 1\n[fmus]\n'
        f'truth = "{fmus / "truth.fmu"}"\nins = "{fmus / "ins.fmu"}"\n'
    )
    return s


def test_portable_and_native_fmus_fly_bit_identically(portable_dir, fmu_dir, schuler, tmp_path):
    csv = {}
    for d in (fmu_dir, portable_dir):
        out = tmp_path / d.name
        r = schuler("fly", scenario(tmp_path, d), "--out", out, "--quiet")
        assert r.returncode == 0, r.stderr
        csv[d.name] = (out / "trajectory.csv").read_bytes()
    assert csv[portable_dir.name] == csv[fmu_dir.name]
    assert csv[fmu_dir.name].count(b"\n") == 302


# What the old system's python3 runs: fmi2Instantiate through fmi2DoStep with ctypes alone,
# printing the outputs after each step with repr (the shortest text of the double).
LOAD_AND_STEP = r'''
import ctypes, sys
lib = ctypes.CDLL(sys.argv[1])
LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)
ALLOC = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t)
FREE = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
class Callbacks(ctypes.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", ALLOC), ("freeMemory", FREE),
                ("stepFinished", ctypes.c_void_p), ("componentEnvironment", ctypes.c_void_p)]
logger = LOGGER(lambda env, name, status, cat, msg: print("log", status, msg.decode(), file=sys.stderr))
libc = ctypes.CDLL(None)
libc.calloc.restype = ctypes.c_void_p
libc.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
libc.free.argtypes = [ctypes.c_void_p]
cb = Callbacks(logger, ALLOC(lambda n, s: libc.calloc(n, s)), FREE(lambda p: libc.free(p)), None, None)
lib.fmi2Instantiate.restype = ctypes.c_void_p
lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
for f in ("fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
          "fmi2DoStep", "fmi2GetReal", "fmi2FreeInstance"):
    getattr(lib, f).restype = ctypes.c_int
c = lib.fmi2Instantiate(b"old", 1, sys.argv[2].encode(), None, ctypes.byref(cb), 0, 0)
assert c, "fmi2Instantiate returned NULL"
c = ctypes.c_void_p(c)
assert lib.fmi2SetupExperiment(c, 0, ctypes.c_double(0), ctypes.c_double(0), 0, ctypes.c_double(0)) == 0
assert lib.fmi2EnterInitializationMode(c) == 0
assert lib.fmi2ExitInitializationMode(c) == 0
vrs = [int(v) for v in sys.argv[3].split(",")]
n = len(vrs)
vr = (ctypes.c_uint * n)(*vrs)
out = (ctypes.c_double * n)()
t = 0.0
for i in range(100):
    assert lib.fmi2DoStep(c, ctypes.c_double(t), ctypes.c_double(0.01), 1) == 0
    t = (i + 1) * 0.01
    assert lib.fmi2GetReal(c, vr, ctypes.c_size_t(n), out) == 0
    print(" ".join(repr(x) for x in out))
lib.fmi2FreeInstance(c)
print("done")
'''


def make_old_root():
    """The Debian 11 root, debootstrapped once (minutes); None and why when it cannot be."""
    if (OLD_ROOT / "usr/lib/python3.9/ctypes/__init__.py").exists():
        return OLD_ROOT, None
    if os.geteuid() != 0:
        return None, "debootstrap and chroot need root"
    if shutil.which("debootstrap") is None:
        return None, "debootstrap is not installed (.ci/run installs it)"
    partial = OLD_ROOT.with_name(OLD_ROOT.name + ".partial")
    shutil.rmtree(partial, ignore_errors=True)
    partial.parent.mkdir(parents=True, exist_ok=True)
    r = subprocess.run(
        ["debootstrap", "--variant=minbase", "--include=python3-minimal,libpython3.9-stdlib", "bullseye",
         str(partial)],
        capture_output=True, text=True, timeout=1800,
    )
    if r.returncode != 0:
        return None, f"debootstrap of Debian 11 failed: {r.stdout[-500:]} {r.stderr[-500:]}"
    partial.rename(OLD_ROOT)
    return OLD_ROOT, None


def guid_and_output_vrs(fmu):
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    vrs = [v.valueReference for v in md.modelVariables
           if v.causality == "output" and v.type == "Real"]
    return md.guid, vrs


def host_run(so, guid, vrs, python):
    return subprocess.run([python, "-c", LOAD_AND_STEP, str(so), guid, ",".join(map(str, vrs))],
                          capture_output=True, text=True, timeout=600)


def test_the_portable_truth_loads_and_steps_in_debian_11(portable_dir, tmp_path):
    root, why = make_old_root()
    if root is None:
        pytest.skip(why)
    libc = sorted((root / "usr/lib/x86_64-linux-gnu").glob("libc-2.*.so")) or sorted(
        (root / "lib/x86_64-linux-gnu").glob("libc-2.*.so"))
    assert libc and "2.31" in libc[0].name, libc
    fmu = portable_dir / "truth.fmu"
    so = shared_object(fmu, tmp_path)
    guid, vrs = guid_and_output_vrs(fmu)
    inside = root / "tmp/schuler-portable"
    shutil.rmtree(inside, ignore_errors=True)
    inside.mkdir(parents=True)
    shutil.copy(so, inside / so.name)
    try:
        old = subprocess.run(
            ["chroot", str(root), "/usr/bin/python3", "-c", LOAD_AND_STEP,
             f"/tmp/schuler-portable/{so.name}", guid, ",".join(map(str, vrs))],
            capture_output=True, text=True, timeout=600,
        )
    finally:
        shutil.rmtree(inside, ignore_errors=True)
    assert old.returncode == 0, old.stderr
    assert old.stdout.endswith("done\n")
    # The same binary on this system: the same numbers to a few ulps. Not the same bits: the
    # .so calls the system's libm (sin, cos, atan2, hypot...), whose last bit differs between
    # glibc 2.31 and this system's; that it flies bit-identically to the native build on one
    # system is test_portable_and_native_fmus_fly_bit_identically.
    here = host_run(so, guid, vrs, "python3")
    assert here.returncode == 0, here.stderr
    assert old.stdout.count("\n") == here.stdout.count("\n") == 101
    a = [[float(x) for x in line.split()] for line in old.stdout.splitlines()[:-1]]
    b = [[float(x) for x in line.split()] for line in here.stdout.splitlines()[:-1]]
    worst = max(abs(x - y) / max(abs(y), 1e-300) for ra, rb in zip(a, b) for x, y in zip(ra, rb)
                if y != 0.0 or x != 0.0)
    same = sum(x == y for ra, rb in zip(a, b) for x, y in zip(ra, rb))
    total = sum(len(r) for r in a)
    print(f"Debian 11 vs host: {same}/{total} values bit-identical, worst relative difference {worst:.3g}")
    assert worst < 1e-9
