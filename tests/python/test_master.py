"""`schuler run` against a co-simulation master written here with fmpy.

Two decay FMUs chained decay1.x -> decay2.u: the Python master below performs the same FMI
calls in the same order (Gauss-Seidel: decay1 steps, then decay2 gets decay1's new output and
steps; Jacobi: decay2 gets decay1's output from the start of the step), so both must agree to
rounding. An independent implementation of the coupling rules, not of the arithmetic.
"""

import csv

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

H, STOP = 0.01, 2.0
PARAMS = {"decay1": {"k": 0.7, "x0": 2.0, "u": 0.5}, "decay2": {"k": 1.3, "x0": -1.0}}
OUTPUTS = ["x", "der_x"]


class Slave:
    """One FMU instance, with its own copy of the unpacked FMU."""

    def __init__(self, path, name, tmp_path):
        md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=extract(str(path), unzipdir=str(tmp_path / name)),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()

    def set(self, name, value):
        self.fmu.setReal([self.vr[name]], [value])

    def get(self, name):
        return self.fmu.getReal([self.vr[name]])[0]


def python_master(fmu, tmp_path, algorithm):
    d1, d2 = (Slave(fmu, n, tmp_path) for n in ("decay1", "decay2"))
    for s, name in ((d1, "decay1"), (d2, "decay2")):
        for k, v in PARAMS[name].items():
            s.set(k, v)
        s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        s.fmu.enterInitializationMode()
    d1.fmu.exitInitializationMode()
    d2.set("u", d1.get("x"))
    d2.fmu.exitInitializationMode()

    def row(t):
        return [t] + [s.get(v) for s in (d1, d2) for v in OUTPUTS]

    rows = [row(0.0)]
    n = round(STOP / H)
    t = 0.0
    for i in range(1, n + 1):
        t1 = STOP if i == n else i * H
        if algorithm == "gauss-seidel":
            d1.fmu.doStep(t, t1 - t)
            d2.set("u", d1.get("x"))
            d2.fmu.doStep(t, t1 - t)
        else:
            d2.set("u", d1.get("x"))
            d1.fmu.doStep(t, t1 - t)
            d2.fmu.doStep(t, t1 - t)
        t = t1
        rows.append(row(t))
    for s in (d1, d2):
        s.fmu.terminate()
        s.fmu.freeInstance()
    return np.array(rows)


def schuler_run(schuler, fmu, out, *extra):
    sets = [a for name, p in PARAMS.items() for k, v in p.items() for a in ("--set", f"{name}.{k}={v}")]
    return schuler(
        "run", "--fmu", f"decay1={fmu}", "--fmu", f"decay2={fmu}",
        "--connect", "decay1.x=decay2.u", *sets,
        "--stop-time", STOP, "--step", H, "--output", out, *extra,
    )


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_schuler_run_matches_a_python_master(fmu_dir, schuler, tmp_path, algorithm):
    fmu = fmu_dir / "decay.fmu"
    out = tmp_path / "run.csv"
    p = schuler_run(schuler, fmu, out, "--algorithm", algorithm)
    assert p.returncode == 0, p.stderr
    with open(out, newline="") as f:
        table = list(csv.DictReader(f))
    assert list(table[0]) == ["time"] + [f"{s}.{v}" for s in ("decay1", "decay2")
                                         for v in ("x", "der_x", "steps")]
    cols = ["time"] + [f"{s}.{v}" for s in ("decay1", "decay2") for v in OUTPUTS]
    ours = np.array([[float(r[c]) for c in cols] for r in table])
    theirs = python_master(fmu, tmp_path, algorithm)
    assert ours.shape == theirs.shape == (201, 5)
    np.testing.assert_allclose(ours, theirs, rtol=1e-9, atol=1e-15)
    assert [int(r["decay2.steps"]) for r in table] == list(range(201))


def test_the_two_algorithms_differ_by_the_one_step_lag(fmu_dir, tmp_path):
    """A guard on the test itself: the comparison above would see a wrong coupling rule."""
    gs = python_master(fmu_dir / "decay.fmu", tmp_path / "gs", "gauss-seidel")
    jac = python_master(fmu_dir / "decay.fmu", tmp_path / "jac", "jacobi")
    assert np.max(np.abs(gs[:, 3] - jac[:, 3])) > 1e-5


def test_schuler_run_refuses_an_algebraic_loop_under_gauss_seidel(fmu_dir, schuler, tmp_path):
    p = schuler_run(schuler, fmu_dir / "decay.fmu", tmp_path / "loop.csv",
                    "--connect", "decay2.x=decay1.u")
    assert p.returncode != 0
    # decay1.u is set by --set, and connected: that is refused first; without it, the loop.
    assert "decay1.u" in p.stderr, p.stderr
    fmu = fmu_dir / "decay.fmu"
    p = schuler("run", "--fmu", f"decay1={fmu}", "--fmu", f"decay2={fmu}",
                "--connect", "decay1.x=decay2.u", "--connect", "decay2.x=decay1.u",
                "--stop-time", 1, "--step", 0.1)
    assert p.returncode != 0
    assert "decay1.x -> decay2.u -> decay2.x -> decay1.u" in p.stderr, p.stderr
    p = schuler("run", "--fmu", f"decay1={fmu}", "--fmu", f"decay2={fmu}",
                "--connect", "decay1.x=decay2.u", "--connect", "decay2.x=decay1.u",
                "--stop-time", 1, "--step", 0.1, "--algorithm", "jacobi")
    assert p.returncode == 0, p.stderr
