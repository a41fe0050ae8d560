"""flight.ssp (`schuler export --ssp`) read and simulated by fmpy, against `schuler fly`.

fmpy 0.3.32's `simulate_ssp` (fmpy/ssp/simulation.py) is a fixed-step Jacobi master: each
step it sets every input connector from the value its source had after the previous step,
steps every component from `time`, then reads the outputs and copies them along the
connections. That is schuler's `--algorithm jacobi` with three differences, found by reading
it and checked below:

1. Each result row is stamped with the time at the *start* of the step but holds the outputs
   at its end: row k is the state at t_k + h.
2. It advances `time += step_size` while `time < stop_time`; summed 0.01s fall short of 60,
   so it takes 6001 steps: its last row is the state at 60.01 s.
3. Every connector starts at 0.0 and no output is read after initialization, so the INS's
   inputs over the first step are 0 instead of the truth's outputs at t = 0 (schuler copies
   those at initialization). The increments dtheta/dvel are ~0 at t = 0 anyway (integrals
   since the start) and f/w are not used (imu_input = increments), but alt_ref is 0 m instead
   of 10 000 m for one step: the baro loop sees e = 10 000 m once, and the INS's vertical
   channel carries a transient (about -3 m decaying over the loop's 100 s time constant),
   which Coriolis, transport-rate and north-gravity terms pass on, much weakened, to the
   horizontal channel.

fmpy also ignores the SSD's parameter bindings (it applies only the ParameterSet its caller
passes) and cannot set String variables; the test passes the non-String bindings and checks
that the String ones equal the FMUs' start values, so that leaving them out changes nothing.

So "fmpy's end state is within the one-step Jacobi lag of schuler's" means, for every compared
signal x (the truth's and the INS's lat .. yaw, and the INS's position error north/east/down):

    |x_fmpy(end) - x_schuler(60 s)|  <=  L_x + 1.25 |S_x(end)| + 1e-12 max|x|

with L_x = max_k |dx_k| + max_k |dx_k - dx_k-1|, dx_k = x(t_k+1) - x(t_k), over schuler's run
(every step recorded): what x can move in the one step by which fmpy's end is ahead (a step
just past the run moves at most as much as the largest step in it, plus the most a step's
change grows from one step to the next); and S_x the startup transient of difference 3 at
fmpy's end, predicted with no fitted constant by the linearized INS error equations of
`startup_transient` from the baro loop's gains (fmu-ins/src/vertical.rs, with the INS's
baro_time_constant of 100 s), 0 for the truth and the attitude. Both parts are checked on
their own first: with rows aligned (fmpy's row k against schuler's step k + 1) the truth
agrees to rounding (1e-12) and the INS differs by S alone (alt and v_down to 1e-4 of S,
v_north, v_east, lat, lon to 5 %).
"""

import csv
import math
import pathlib
import zipfile

import numpy as np
import pytest
from lxml import etree

import fmpy.ssp
from fmpy import read_model_description
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

H, STOP = 0.01, 60.0
STATE = ["lat", "lon", "alt", "v_north", "v_east", "v_down", "roll", "pitch", "yaw"]
# The default flight reads increments, so only those (and the altitude) are wired.
IMU = [f"{q}_{a}" for q in ("dtheta", "dvel") for a in "xyz"]
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
SCHEMA = pathlib.Path(fmpy.ssp.__file__).parent / "schema"

# WGS-84 and the earth rate, written here independently of the nav crate.
A, F, OMEGA = 6378137.0, 1 / 298.257223563, 7.292115e-5


@pytest.fixture(scope="module")
def ssp(fmu_dir):
    p = fmu_dir / "flight.ssp"
    assert p.is_file(), f"run `schuler export --test-fmus --ssp --out {fmu_dir}` first"
    return p


def bindings(ssd):
    """(component, name) -> (type, value text) of every parameter binding."""
    out = {}
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for s in b.parameterValues:
                for p in s.parameters:
                    out[(c.name, p.name)] = (p.type, p.value)
    return out


def test_the_ssd_is_valid_ssp_and_holds_the_default_flight(ssp, fmu_dir):
    ssd = read_ssd(str(ssp), validate=True)  # the SSP 1.0 XSDs shipped with fmpy
    assert ssd.version == "1.0" and ssd.name == "flight"
    comps = {c.name: c for c in ssd.system.elements}
    assert list(comps) == ["truth", "ins"]
    for name, c in comps.items():
        assert (c.type, c.source) == ("application/x-fmu-sharedlibrary", f"resources/{name}.fmu")

    # The 1.0 schema takes inline parameter sets as lax `any` content: validate them here.
    with zipfile.ZipFile(ssp) as z:
        assert sorted(z.namelist()) == [
            "SystemStructure.ssd", "resources/ins.fmu", "resources/truth.fmu"]
        for n in ("truth", "ins"):
            assert z.read(f"resources/{n}.fmu") == (fmu_dir / f"{n}.fmu").read_bytes()
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    ssv = etree.XMLSchema(file=str(SCHEMA / "SystemStructureParameterValues.xsd"))
    sets = root.findall(".//ssd:ParameterValues/ssv:ParameterSet", NS)
    assert len(sets) == 2
    for s in sets:
        assert ssv.validate(s), ssv.error_log

    # Connectors: every output, the connected inputs, the bound parameters.
    for name, c in comps.items():
        md = read_model_description(str(fmu_dir / f"{name}.fmu"))
        kinds = {k.name: k.kind for k in c.connectors}
        for v in md.modelVariables:
            if v.causality == "output":
                assert kinds.pop(v.name) == "output", v.name
        assert set(kinds.values()) <= {"input", "parameter"}
    ins_kinds = {k.name: k.kind for k in comps["ins"].connectors}
    assert {n for n, k in ins_kinds.items() if k == "input"} == set(IMU) | {"alt_ref"}
    assert {n for n, k in ins_kinds.items() if k == "parameter"} == {
        "imu_grade", "seed", *[f"{s}0" for s in STATE]}

    wires = {(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections}
    assert wires == {("truth", "alt", "ins", "alt_ref")} | {
        ("truth", x, "ins", x) for x in IMU}

    b = bindings(ssd)
    assert b[("truth", "mission")] == ("String", "london-amsterdam")
    assert b[("ins", "imu_grade")] == ("String", "navigation")
    assert b[("ins", "seed")] == ("Integer", "1")
    assert all(b[("ins", f"{s}0")][0] == "Real" for s in STATE)
    assert len(b) == 3 + len(STATE)


def fmpy_parameters(ssd, fmu_dir):
    """The SSD's bindings as the ParameterSet simulate_ssp applies (names `component.var`).

    fmpy cannot set Strings; those bindings must equal the FMU's start values."""
    ps = ParameterSet(name="bindings")
    starts = {}
    for n in ("truth", "ins"):
        md = read_model_description(str(fmu_dir / f"{n}.fmu"))
        starts.update({(n, v.name): v.start for v in md.modelVariables})
    for (comp, name), (kind, value) in bindings(ssd).items():
        if kind == "String":
            assert starts[(comp, name)] == value, (comp, name)
        else:
            ps.parameters.append(Parameter(name=f"{comp}.{name}", type=kind, value=value))
    return ps


def radii(lat):
    e2 = F * (2 - F)
    w = 1 - e2 * np.sin(lat) ** 2
    return A * (1 - e2) / w**1.5, A / np.sqrt(w)


def position_error(lat_t, lon_t, h_t, lat_i, lon_i, h_i):
    r_n, r_e = radii(lat_t)
    d_lon = (lon_i - lon_t + np.pi) % (2 * np.pi) - np.pi
    return (lat_i - lat_t) * (r_n + h_t), d_lon * (r_e + h_t) * np.cos(lat_t), -(h_i - h_t)


def startup_transient(n, lat, h, v_n, v_e, g, e0, tau):
    """fmpy minus schuler, step by step, from the first step's baro error e0 (m) that fmpy's
    zero alt_ref adds: the linearized vertical channel with the baro loop of vertical.rs
    (h' = -v_D - k1 e, v_D' = -(2g/R) h + k2 e + a, a' = k3 e), its Coriolis,
    transport-rate and north-gravity coupling into v_N, v_E, and the position it integrates
    to. Returns a dict
    of arrays; element k is the difference after step k + 1."""
    r_n, r_e = radii(lat)
    r = math.sqrt(r_n * r_e) + h
    k1, k2, k3 = 3 / tau, 3 / tau**2 + 2 * g / r, 1 / tau**3
    dh = dv = da = dv_e = dv_n = dlat = dlon = 0.0
    out = {k: np.empty(n) for k in ("alt", "v_down", "v_north", "v_east", "lat", "lon")}
    c_e = 2 * OMEGA * math.cos(lat) + v_e / (r_e + h)  # d(v_E')/d(v_D)
    c_n = v_n / (r_n + h)  # d(v_N')/d(v_D)
    c_ne = -(2 * OMEGA * math.sin(lat) + 2 * v_e * math.tan(lat) / (r_e + h))  # d(v_N')/d(v_E)
    g_nh = -8.08e-9 * math.sin(2 * lat)  # d(g_N)/dh, Groves eq. 2.140
    for k in range(n):
        # The strapdown update, from the state at the start of the step ...
        dv_n += (c_n * dv + c_ne * dv_e + g_nh * dh) * H
        dv_e += c_e * dv * H
        dlat += (dv_n / (r_n + h) - v_n * dh / (r_n + h) ** 2) * H
        dlon += (dv_e / ((r_e + h) * math.cos(lat))
                 - v_e * dh / ((r_e + h) ** 2 * math.cos(lat))) * H
        dh -= dv * H
        dv -= 2 * g / r * dh * H
        # ... then the baro loop's correction, which the first step's e0 enters.
        e = dh + (e0 if k == 0 else 0.0)
        dh -= k1 * e * H
        dv += (k2 * e + da) * H
        da += k3 * e * H
        for key, x in (("alt", dh), ("v_down", dv), ("v_north", dv_n), ("v_east", dv_e),
                       ("lat", dlat), ("lon", dlon)):
            out[key][k] = x
    return out


@pytest.fixture(scope="module")
def both(ssp, fmu_dir, schuler, tmp_path_factory):
    ssd = read_ssd(str(ssp))
    theirs = simulate_ssp(str(ssp), stop_time=STOP, step_size=H,
                          parameter_set=fmpy_parameters(ssd, fmu_dir))
    out = tmp_path_factory.mktemp("ssp") / "out"
    p = schuler("fly", ssp, "--algorithm", "jacobi", "--stop-time", STOP, "--step", H,
                "--output-interval", H, "--out", out, "--quiet")
    assert p.returncode == 0, p.stderr
    with open(out / "trajectory.csv", newline="") as f:
        table = list(csv.reader(f))
    header = table[0]
    rows = np.array([[float(x) for x in r] for r in table[1:]])
    ours = {name: rows[:, i] for i, name in enumerate(header)}
    # The baro loop's time constant: the INS's start value (the SSP does not bind it).
    md = read_model_description(str(fmu_dir / "ins.fmu"))
    assert ("ins", "baro_time_constant") not in bindings(ssd)
    ours["tau"] = float(next(v.start for v in md.modelVariables
                             if v.name == "baro_time_constant"))
    return ours, theirs


def test_simulate_ssp_runs_6001_steps_stamped_at_their_start(both):
    ours, theirs = both
    assert len(ours["time"]) == 6001 and ours["time"][-1] == STOP
    t = theirs["time"]
    assert len(t) == 6001  # one more step than 60 / 0.01
    assert t[0] == 0.0 and abs(t[-1] - STOP) < 1e-9 and t[-1] < STOP
    # Row k holds the state at t_k + h: the truth (no inputs) matches schuler's next step to
    # rounding, and is a full step away from schuler's row of the same stamp.
    for s in STATE + ["dtheta_x", "dvel_z", "gravity"]:
        a, b = theirs[f"truth.{s}"][:-1], ours[f"truth.{s}"][1:]
        scale = max(np.abs(b).max(), 1e-300)
        assert np.abs(a - b).max() <= 1e-12 * scale, s
    lag = np.abs(theirs["truth.lon"][:-1] - ours["truth.lon"][:-1]).max()
    assert lag == pytest.approx(np.abs(np.diff(ours["truth.lon"])).max(), rel=1e-6)


def predicted(ours, n):
    return startup_transient(
        n, ours["truth.lat"][0], ours["truth.alt"][0], ours["truth.v_north"][0],
        ours["truth.v_east"][0], ours["truth.gravity"][0],
        e0=ours["truth.alt"][0] - 0.0,  # schuler's alt_ref over the first step minus fmpy's
        tau=ours["tau"])


def test_aligned_the_ins_differs_by_the_predicted_startup_transient_only(both):
    ours, theirs = both
    n = 6000
    s = predicted(ours, n)
    for key in ("alt", "v_down", "v_east", "v_north", "lat", "lon"):
        d = theirs[f"ins.{key}"][:n] - ours[f"ins.{key}"][1:n + 1]
        pred = s[key]
        # The vertical channel to 1e-4 of its size, the horizontal couplings (first order:
        # no Schuler feedback through the tilt, no products of differences) to 5 %; measured:
        # < 2e-5 and < 2 %.
        tol = (1e-4 if key in ("alt", "v_down") else 0.05) * np.abs(pred).max()
        worst = np.abs(d - pred).max()
        assert worst <= tol, (key, worst, tol, d[-1], pred[-1])
    # Much smaller than a step's lag in position: fmpy's master is Jacobi, not Gauss-Seidel
    # (which would shift the INS by a whole step of the truth's motion).
    for key in ("lat", "lon"):
        d = np.abs(theirs[f"ins.{key}"][:n] - ours[f"ins.{key}"][1:n + 1]).max()
        assert d < 0.01 * np.abs(np.diff(ours[f"truth.{key}"])).max(), key


def test_the_end_state_is_within_one_step_of_jacobi_lag(both):
    ours, theirs = both
    n = 6001  # fmpy's steps: its end is after step 6001
    s = predicted(ours, n)
    lat_t, h_t = ours["truth.lat"][-1], ours["truth.alt"][-1]
    r_n, r_e = radii(lat_t)
    s["err.north"] = s["lat"] * (r_n + h_t)
    s["err.east"] = s["lon"] * (r_e + h_t) * math.cos(lat_t)
    s["err.down"] = -s["alt"]

    # fmpy's position error, computed here; schuler's from its CSV.
    err = position_error(*(theirs[f"truth.{x}"] for x in ("lat", "lon", "alt")),
                         *(theirs[f"ins.{x}"] for x in ("lat", "lon", "alt")))
    fm = {f"err.{k}": v for k, v in zip(("north", "east", "down"), err)}
    fm.update({k: theirs[k] for k in theirs.dtype.names})

    report = []
    for name in ([f"truth.{x}" for x in STATE] + [f"ins.{x}" for x in STATE]
                 + ["err.north", "err.east", "err.down"]):
        x = ours[name]
        dx = np.diff(x)
        lag = np.abs(dx).max() + np.abs(np.diff(dx)).max()
        key = name.split(".", 1)[1] if name.startswith("ins.") else name
        transient = abs(s[key][-1]) if (name.startswith(("ins.", "err."))
                                        and key in s) else 0.0
        bound = lag + 1.25 * transient + 1e-12 * np.abs(x).max()
        diff = abs(fm[name][-1] - x[-1])
        report.append((name, diff, lag, transient, bound))
        assert diff <= bound, report[-1]
    # Not vacuous: fmpy's end really is a step ahead (the lag term carries the position) ...
    by = {r[0]: r for r in report}
    assert by["truth.lon"][1] == pytest.approx(by["truth.lon"][2], rel=1e-6)
    assert by["ins.lon"][1] > 0.9 * by["ins.lon"][2]
    # ... and the startup transient carries the vertical channel.
    assert by["ins.alt"][1] > 100 * by["ins.alt"][2]
    print("\n".join(f"{n:16s} |diff| {d:.3e}  lag {lg:.3e}  transient {t:.3e}  bound {b:.3e}"
                    for n, d, lg, t, b in report))
