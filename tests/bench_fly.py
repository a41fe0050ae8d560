"""Benchmark: London -> Amsterdam for one hour at 100 Hz (360 000 coupled steps), flown by
schuler's master and by a Python master over fmpy, printing wall times and ratios next to the
targets. It prints figures; it is not a pass/fail test (pytest does not collect it).

    cargo build --release -p runner
    .venv/bin/python tests/bench_fly.py            # any Python with fmpy and numpy

Options: --bin (default target/release/schuler, or $SCHULER_BIN), --repeat N (schuler runs
per figure, best taken; default 3), --fmpy-seconds T (simulated seconds for the fmpy master,
default 3600; its rate is scaled to the hour when shorter).

What is measured, all on the same two FMU files (exported by the binary into a temporary
folder, so that they hold the libraries built with it):

- master loop: `schuler fly` with --output-interval 3600, i.e. Master::run reporting only at
  t = 0 and at the end; `wall_time_s` of summary.json (instantiation, initialization and the
  360 000 Gauss-Seidel steps; not the process start, FMU unpacking or plots). The steps/s
  figure takes off the instantiation and initialization (the truth flies its mission into
  Chebyshev series then), measured as the `wall_time_s` of a one-step run.
- fly, output every 1 s: the same with --output-interval 1 (3601 rows of trajectory.csv,
  each with the position error), `wall_time_s` again; and the whole process's wall time
  (unpacking the FMUs, the run, summary.json, 9 SVG plots, report.html).
- fmpy master: two fmpy FMU2Slave instances, the Gauss-Seidel loop of
  tests/python/test_fly.py (truth.doStep, getReal of the 13 signals the INS reads, setReal,
  ins.doStep), no recording; timed around the step loop only.

Targets: master loop >= 3 M coupled steps/s on one core; >= 15x faster than the fmpy master;
fly with output every 1 s within 1.5x of the master loop alone, both the run and the whole
process.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]
H, HOUR = 0.01, 3600.0
STEPS = round(HOUR / H)
STATE = ["lat", "lon", "alt", "v_north", "v_east", "v_down", "roll", "pitch", "yaw"]
IMU = [f"{q}_{a}" for q in ("dtheta", "dvel", "f", "w") for a in "xyz"]


def schuler_fly(exe, scenario, out, interval, stop=HOUR):
    """One `schuler fly` run: (wall_time_s from summary.json, process wall time, summary)."""
    began = time.perf_counter()
    p = subprocess.run([str(exe), "fly", str(scenario), "--stop-time", str(stop),
                        "--step", str(H), "--output-interval", str(interval),
                        "--out", str(out), "--quiet"], capture_output=True, text=True)
    total = time.perf_counter() - began
    if p.returncode != 0:
        sys.exit(f"schuler fly failed: {p.stderr}")
    s = json.loads((out / "summary.json").read_text())
    assert s["completed"] and s["steps"] == round(stop / H), s
    return s["wall_time_s"], total, s


class Slave:
    def __init__(self, path, name, tmp):
        md = read_model_description(str(path))
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid,
                             unzipDirectory=extract(str(path), unzipdir=str(tmp / name)),
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]


def fmpy_master(fmu_dir, tmp, seconds):
    """The Gauss-Seidel loop of test_fly.py; returns (loop wall time, steps, INS end state)."""
    truth = Slave(fmu_dir / "truth.fmu", "truth", tmp)
    ins = Slave(fmu_dir / "ins.fmu", "ins", tmp)
    truth.fmu.setString(truth.vr(["mission"]), ["london-amsterdam"])
    for s in (truth, ins):
        s.fmu.setupExperiment(startTime=0.0, stopTime=HOUR)
        s.fmu.enterInitializationMode()
    truth.fmu.exitInitializationMode()
    ins.fmu.setReal(ins.vr([f"{n}0" for n in STATE]), truth.fmu.getReal(truth.vr(STATE)))
    src, dst = truth.vr(["alt"] + IMU), ins.vr(["alt_ref"] + IMU)
    ins.fmu.setReal(dst, truth.fmu.getReal(src))
    ins.fmu.exitInitializationMode()
    n = round(seconds / H)
    t_do, i_do = truth.fmu.doStep, ins.fmu.doStep
    get, put = truth.fmu.getReal, ins.fmu.setReal
    began = time.perf_counter()
    t = 0.0
    for i in range(1, n + 1):
        t1 = i * H
        t_do(t, t1 - t)
        put(dst, get(src))
        i_do(t, t1 - t)
        t = t1
    loop = time.perf_counter() - began
    end = list(ins.fmu.getReal(ins.vr(["lat", "lon", "alt"])))
    for s in (truth, ins):
        s.fmu.terminate()
        s.fmu.freeInstance()
    return loop, n, end


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", default=os.environ.get("SCHULER_BIN", "target/release/schuler"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--fmpy-seconds", type=float, default=HOUR)
    args = ap.parse_args()
    exe = pathlib.Path(args.bin)
    exe = exe if exe.is_absolute() else ROOT / exe
    if not exe.is_file():
        sys.exit(f"no {exe}: cargo build --release -p runner")

    with tempfile.TemporaryDirectory(prefix="bench-fly-") as d:
        tmp = pathlib.Path(d)
        fmu_dir = tmp / "fmu"
        subprocess.run([str(exe), "export", "--out", str(fmu_dir)], check=True,
                       capture_output=True)
        scenario = tmp / "bench.toml"
        scenario.write_text(f'mission = "london-amsterdam"\nalgorithm = "gauss-seidel"\n'
                            f'[fmus]\ntruth = "{fmu_dir / "truth.fmu"}"\n'
                            f'ins = "{fmu_dir / "ins.fmu"}"\n')

        print(f"London -> Amsterdam, {HOUR:.0f} s at {1 / H:.0f} Hz = {STEPS} coupled steps "
              f"(truth -> ins, Gauss-Seidel); {exe.relative_to(ROOT) if exe.is_relative_to(ROOT) else exe}; "
              f"best of {args.repeat}")
        init = min(schuler_fly(exe, scenario, tmp / f"i{i}", H, stop=H)[0]
                   for i in range(args.repeat))
        loop = min(schuler_fly(exe, scenario, tmp / f"a{i}", HOUR)[0]
                   for i in range(args.repeat))
        runs = [schuler_fly(exe, scenario, tmp / f"b{i}", 1.0) for i in range(args.repeat)]
        fly_run = min(r[0] for r in runs)
        fly_total = min(r[1] for r in runs)
        rows = runs[0][2]["rows"]

        f_loop, f_steps, f_end = fmpy_master(fmu_dir, tmp, args.fmpy_seconds)
        f_hour = f_loop * STEPS / f_steps

        rate = STEPS / (loop - init)
        print(f"  schuler master run (output at 0 and 3600 s)   {loop:8.3f} s, of which "
              f"instantiation + initialization {init * 1e3:.1f} ms (a one-step run)")
        print(f"  schuler master loop, steps only             {loop - init:8.3f} s  "
              f"{rate / 1e6:5.2f} M coupled steps/s   (target >= 3 M/s)")
        print(f"  fmpy master (Python loop, 2 x FMU2Slave)    {f_hour:8.3f} s  "
              f"{STEPS / f_hour / 1e6:5.3f} M coupled steps/s"
              + ("" if f_steps == STEPS else f"   ({f_steps} steps timed, scaled)"))
        print(f"  schuler vs fmpy                             {f_hour / loop:8.1f} x faster"
              f"               (target >= 15x)")
        print(f"  schuler fly, output every 1 s ({rows} rows)  {fly_run:8.3f} s  "
              f"= {fly_run / loop:.2f} x the loop alone      (target <= 1.5x)")
        print(f"  schuler fly, whole process (+ unpacking, plots, report) "
              f"{fly_total:6.3f} s = {fly_total / loop:.2f} x the loop alone   (target <= 1.5x)")
        if f_steps == STEPS:
            # Both masters flew the same thing: the INS end positions agree to rounding.
            with open(tmp / "b0" / "trajectory.csv") as f:
                header = f.readline().strip().split(",")
                last = f.readlines()[-1].strip().split(",")
            ours = [float(last[header.index(f"ins.{n}")]) for n in ("lat", "lon", "alt")]
            d = max(abs(a - b) for a, b in zip(ours[:2], f_end[:2])) * 6.4e6
            print(f"  (same flight: INS end position of the two masters within {d:.1e} m)")


if __name__ == "__main__":
    main()
