"""The INS FMU under fmpy (issue "IMU/INS FMU", must-show list): it validates, and simulated
alone, fed a truth flight that fmpy recorded from the truth FMU, it flies that flight.

fmpy's co-simulation loop applies the inputs at time t and then calls doStep(t, h): the INS
would see the truth's counters one step late (its first step would have zero increments, so
it would fall for 0.01 s and carry that 0.098 m/s into the vertical channel: 2.3 m of height
error at 60 s with a plain table of the recorded truth). A Gauss-Seidel
master that steps the truth first hands the INS the counters at t + h; the input table does
the same here: the row at time t carries the truth's values at t + h, and a repeated row at
t = 0 (an input event) gives the INS the values at 0 during initialization (fmpy applies the
left side of an event there), as its initial counters, and those at h for the first step (the
right side). fmpy interpolates continuous inputs linearly, which
is exact at the communication points: the table rows are those points.
"""

import numpy as np
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

STEP = 0.01
STOP = 60.0
COUNTERS = ["dtheta_x", "dtheta_y", "dtheta_z", "dvel_x", "dvel_y", "dvel_z"]
STATE = ["lat", "lon", "alt", "v_north", "v_east", "v_down", "roll", "pitch", "yaw"]
STATE0 = [s + "0" for s in ["lat", "lon", "alt", "v_north", "v_east", "v_down", "roll", "pitch", "yaw"]]


def error_ned(lat_t, lon_t, alt_t, lat_i, lon_i, alt_i):
    """INS minus truth, north/east/down metres, on the WGS-84 ellipsoid."""
    a, e2 = 6378137.0, 0.006694379990141317
    w = 1.0 - e2 * np.sin(lat_t) ** 2
    r_e = a / np.sqrt(w)
    r_n = r_e * (1.0 - e2) / w
    dlon = (lon_i - lon_t + np.pi) % (2.0 * np.pi) - np.pi
    return np.array([
        (lat_i - lat_t) * (r_n + alt_t),
        dlon * (r_e + alt_t) * np.cos(lat_t),
        -(alt_i - alt_t),
    ])


def record_truth(fmu_dir):
    return simulate_fmu(
        str(fmu_dir / "truth.fmu"),
        stop_time=STOP,
        step_size=STEP,
        output_interval=STEP,
        output=STATE + COUNTERS,
    )


def input_table(truth):
    """Rows (t, values at t + h), after two rows with the values at 0: one at -h (fmpy holds
    the first row for any time up to the first one, so the event at 0 needs a row before it)
    and one at 0, the left side of the event that initialization reads."""
    n = len(truth)
    names = COUNTERS + ["alt_ref"]
    signals = np.zeros(n + 1, dtype=[("time", np.float64)] + [(k, np.float64) for k in names])
    signals["time"][0] = -STEP
    signals["time"][1] = 0.0
    signals["time"][2:] = truth["time"][:-1]
    for k in names:
        src = truth["alt" if k == "alt_ref" else k]
        signals[k][:2] = src[0]
        signals[k][2:] = src[1:]
    return signals


def test_the_ins_fmu_validates(fmu_dir):
    assert validate_fmu(str(fmu_dir / "ins.fmu")) == []


def test_the_ins_alone_flies_a_recorded_truth(fmu_dir):
    truth = record_truth(fmu_dir)
    assert len(truth) == round(STOP / STEP) + 1
    np.testing.assert_allclose(truth["time"], np.arange(len(truth)) * STEP, rtol=0, atol=1e-9)
    signals = input_table(truth)
    start = {s0: float(truth[s][0]) for s, s0 in zip(STATE, STATE0)}
    start["imu_grade"] = "ideal"
    ins = simulate_fmu(
        str(fmu_dir / "ins.fmu"),
        stop_time=STOP,
        step_size=STEP,
        output_interval=STEP,
        start_values=start,
        input=signals,
        output=STATE,
    )
    assert len(ins) == len(truth)
    np.testing.assert_allclose(ins["time"], truth["time"], rtol=0, atol=1e-9)
    e = error_ned(truth["lat"][-1], truth["lon"][-1], truth["alt"][-1],
                  ins["lat"][-1], ins["lon"][-1], ins["alt"][-1])
    moved = error_ned(truth["lat"][0], truth["lon"][0], truth["alt"][0],
                      truth["lat"][-1], truth["lon"][-1], truth["alt"][-1])
    print(f"INS - truth at {STOP} s: N/E/D {e} m (the truth flew {np.hypot(*moved[:2]):.0f} m)")
    assert np.hypot(moved[0], moved[1]) > 5000.0
    assert np.all(np.abs(e) <= 0.1), e
    # Along the way too, and the velocity.
    for k in range(0, len(truth), 500):
        ek = error_ned(truth["lat"][k], truth["lon"][k], truth["alt"][k],
                       ins["lat"][k], ins["lon"][k], ins["alt"][k])
        assert np.all(np.abs(ek) <= 0.1), (truth["time"][k], ek)
    for v in ["v_north", "v_east", "v_down"]:
        np.testing.assert_allclose(ins[v], truth[v], rtol=0, atol=1e-3)
