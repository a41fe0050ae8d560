"""The export layer's test FMU against its exact solution, run by fmpy and by `schuler simulate`.

dx/dt = -k x + u with constant u has x(t) = u/k + (x0 - u/k) exp(-k t). The FMU's step is the
exact exponential, so the only error left is rounding: 1e-9 relative is a loose bound.
"""

import io

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

K, X0, U = 0.7, 2.0, 0.5


def exact(t):
    return U / K + (X0 - U / K) * np.exp(-K * t)


def test_every_packaged_fmu_validates(fmu_dir):
    fmus = sorted(fmu_dir.glob("*.fmu"))
    assert fmus
    for fmu in fmus:
        assert validate_fmu(str(fmu)) == [], fmu.name


def test_fmpy_matches_the_exact_solution(fmu_dir):
    r = simulate_fmu(
        str(fmu_dir / "decay.fmu"),
        stop_time=5.0,
        step_size=0.01,
        output_interval=0.01,
        start_values={"k": K, "x0": X0, "u": U},
    )
    assert len(r) == 501
    np.testing.assert_allclose(r["x"], exact(r["time"]), rtol=1e-9, atol=0)
    np.testing.assert_allclose(r["der_x"], -K * r["x"] + U, rtol=1e-9, atol=1e-15)
    assert r["steps"][-1] == 500


def test_schuler_simulate_matches_the_exact_solution(fmu_dir, schuler, tmp_path):
    out = tmp_path / "decay.csv"
    p = schuler(
        "simulate", fmu_dir / "decay.fmu", "--stop-time", 5, "--step", 0.01,
        "--start-value", f"k={K}", "--start-value", f"x0={X0}", "--start-value", f"u={U}",
        "--output", out,
    )
    assert p.returncode == 0, p.stderr
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert data.dtype.names[0] == "time"
    assert len(data) == 501
    np.testing.assert_allclose(data["time"], np.arange(501) * 0.01, rtol=0, atol=1e-12)
    np.testing.assert_allclose(data["x"], exact(data["time"]), rtol=1e-9, atol=0)


def test_schuler_and_fmpy_agree_on_string_and_integer_parameters(fmu_dir, schuler):
    """Euler with 10 sub-steps is not exact: both masters must see the same inexact answer."""
    args = {"k": K, "x0": X0, "u": U, "method": "euler", "substeps": 10}
    r = simulate_fmu(str(fmu_dir / "decay.fmu"), stop_time=2.0, step_size=0.1,
                     output_interval=0.1, start_values=args)
    p = schuler("simulate", fmu_dir / "decay.fmu", "--stop-time", 2, "--step", 0.1,
                *[a for k, v in args.items() for a in ("--start-value", f"{k}={v}")])
    assert p.returncode == 0, p.stderr
    data = np.genfromtxt(io.StringIO(p.stdout), delimiter=",", names=True)
    np.testing.assert_allclose(data["x"], r["x"], rtol=1e-12)
    assert abs(data["x"][-1] - exact(2.0)) > 1e-6


@pytest.mark.parametrize("bad", ["method=bogus", "k=-1", "substeps=0"])
def test_schuler_simulate_refuses_bad_parameters(fmu_dir, schuler, bad):
    p = schuler("simulate", fmu_dir / "decay.fmu", "--stop-time", 1, "--start-value", bad)
    assert p.returncode != 0
    name = bad.split("=")[0]
    assert name in p.stderr, p.stderr


def test_schuler_info_lists_variables_units_and_capabilities(fmu_dir, schuler):
    p = schuler("info", fmu_dir / "decay.fmu")
    assert p.returncode == 0, p.stderr
    assert "modelIdentifier decay" in p.stdout
    assert "get/set state yes" in p.stdout
    line = next(l for l in p.stdout.splitlines() if l.startswith("der_x "))
    assert "1/s" in line and "output" in line
