"""`schuler info` and `simulate` on broken FMUs: one line naming the problem, a non-zero exit,
and nothing written outside a temporary folder."""

import zipfile

import pytest


def make_zip(path, entries):
    with zipfile.ZipFile(path, "w") as z:
        for name, data in entries.items():
            z.writestr(name, data)
    return path


def good_entries(fmu_dir):
    with zipfile.ZipFile(fmu_dir / "decay.fmu") as z:
        return {n: z.read(n) for n in z.namelist()}


CASES = {
    "not_a_zip": (lambda d, e: b"this is not a zip archive", "not a zip archive"),
    "no_model_description": (
        lambda d, e: {k: v for k, v in e.items() if k != "modelDescription.xml"},
        "no modelDescription.xml",
    ),
    "malformed_xml": (
        lambda d, e: {**e, "modelDescription.xml": b"<fmiModelDescription fmiVersion='2.0'"},
        "malformed modelDescription.xml",
    ),
    "missing_binary": (
        lambda d, e: {k: v for k, v in e.items() if not k.startswith("binaries/")},
        "missing binary binaries/linux64/decay.so for this platform (x86_64-linux); "
        "the FMU holds no binary at all",
    ),
    "only_other_platforms": (
        lambda d, e: {**{k: v for k, v in e.items() if not k.startswith("binaries/")},
                      "binaries/win64/decay.dll": b"MZ", "binaries/darwin64/decay.dylib": b"x"},
        "missing binary binaries/linux64/decay.so for this platform (x86_64-linux); "
        "the FMU holds binaries for darwin64, win64",
    ),
    "parent_escape": (lambda d, e: {**e, "../escaped.txt": b"x"}, "escape the extraction folder"),
    "absolute_path": (
        lambda d, e: {**e, str(d / "absolute.txt"): b"x"},
        "escape the extraction folder",
    ),
}


@pytest.mark.parametrize("command", ["info", "simulate"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_broken_fmu_gives_one_line_error(fmu_dir, schuler, tmp_path, case, command):
    work = tmp_path / "work"
    work.mkdir()
    make, expected = CASES[case]
    content = make(tmp_path, good_entries(fmu_dir))
    fmu = tmp_path / "work" / "broken.fmu"
    if isinstance(content, bytes):
        fmu.write_bytes(content)
    else:
        make_zip(fmu, content)
    before = sorted(p.name for p in tmp_path.rglob("*"))

    args = [command, fmu] + (["--stop-time", 1] if command == "simulate" else [])
    p = schuler(*args, cwd=work)

    assert p.returncode != 0
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert expected in lines[0], lines[0]
    assert "broken.fmu" in lines[0]
    assert sorted(p.name for p in tmp_path.rglob("*")) == before
    assert p.stdout == ""
