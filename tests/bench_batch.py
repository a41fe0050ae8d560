"""Benchmark: a Monte Carlo batch of the one-hour London -> Amsterdam flight at 100 Hz,
navigation grade, with `schuler batch` on one thread and on two, printing the wall time, the
runs per second, the speed-up and each run's peak memory next to the targets. It prints
figures; it is not a pass/fail test (pytest does not collect it).

    cargo build --release -p runner
    python3 tests/bench_batch.py                 # 1000 runs on 2 threads and on 1 (~3 min)
    python3 tests/bench_batch.py --runs 100      # a quicker look

Options: --bin (default target/release/schuler, or $SCHULER_BIN), --runs N (default 1000),
--threads T (the parallel run, default 2).

Both batches fly the same N runs (the statistics are bit-identical whatever the thread count,
which is checked here too); `wall_time_s` is read from each batch's summary.json (the runs
and the statistics, not the process start), the peak resident memory from the batch
process's high-water mark (Linux /proc). Targets (issue 6): 1000 runs <= 75 s on two cores,
speed-up from 1 to 2 threads >= 1.8, peak memory <= 200 MB.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def peak_mb(pid):
    """The peak resident memory so far of a live process, MB (Linux: VmHWM), else None."""
    try:
        for line in pathlib.Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def batch(exe, runs, threads, out):
    """One `schuler batch`: (summary.json, peak RSS in MB, stats.csv bytes)."""
    p = subprocess.Popen([str(exe), "batch", "london-amsterdam", "--runs", str(runs),
                          "--threads", str(threads), "--out", str(out), "--quiet"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    # The kernel's maxrss of a child counts the Python process it was forked from, so the
    # child's own high-water mark is read while it runs (it only grows).
    peak = 0.0
    while p.poll() is None:
        peak = max(peak, peak_mb(p.pid) or 0.0)
        time.sleep(0.05)
    err = p.stderr.read().decode()
    p.stderr.close()
    if p.returncode != 0:
        sys.exit(f"schuler batch failed: {err}")
    summary = json.loads((out / "summary.json").read_text())
    assert summary["ok"] == runs, summary
    return summary, peak, (out / "stats.csv").read_bytes()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", default=os.environ.get("SCHULER_BIN", "target/release/schuler"))
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    exe = pathlib.Path(args.bin)
    exe = exe if exe.is_absolute() else ROOT / exe
    if not exe.is_file():
        sys.exit(f"no {exe}: cargo build --release -p runner")

    n, t = args.runs, args.threads
    print(f"schuler batch london-amsterdam: {n} runs of 3600 s at 100 Hz, navigation grade; "
          f"{os.cpu_count()} cores here")
    with tempfile.TemporaryDirectory(prefix="bench-batch-") as d:
        tmp = pathlib.Path(d)
        par, par_mb, par_stats = batch(exe, n, t, tmp / "parallel")
        one, one_mb, one_stats = batch(exe, n, 1, tmp / "serial")
    if par_stats != one_stats:
        sys.exit(f"the statistics differ between 1 and {t} threads")
    scale = 1000 / n
    wall = par["wall_time_s"]
    print(f"  {t} threads  {wall:7.2f} s  {par['runs_per_second']:6.2f} runs/s  "
          f"peak {par_mb:5.1f} MB"
          + (f"   -> 1000 runs in {wall * scale:.1f} s" if n != 1000 else "")
          + "   (target: 1000 runs <= 75 s)")
    print(f"  1 thread   {one['wall_time_s']:7.2f} s  {one['runs_per_second']:6.2f} runs/s  "
          f"peak {one_mb:5.1f} MB")
    print(f"  speed-up 1 -> {t} threads: {one['wall_time_s'] / wall:.2f}   (target >= 1.8); "
          f"peak memory {max(par_mb, one_mb):.1f} MB (target <= 200 MB); "
          f"stats.csv identical")


if __name__ == "__main__":
    main()
