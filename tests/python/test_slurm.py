"""examples/slurm_batch.sh, the Slurm job array of docs/batches.md, run for real on a one-node Slurm
cluster that this test starts itself: Debian's munge and slurm-wlm (munged, then slurmctld and
slurmd, as root), with their key, slurm.conf, state, spool and logs in a temporary folder and
ports of their own, stopped at the end (so the test runs again and again, and beside any other
Slurm on the machine). The script's four array tasks of a 40-run batch and its merge job write
what the unsharded batch writes, byte for byte.

Skipped, saying why, only where the daemons cannot run: not root, or the packages missing
(`apt-get install slurm-wlm munge`, which .ci/run does)."""

import datetime
import json
import os
import pathlib
import shutil
import socket
import subprocess
import tempfile
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "examples" / "slurm_batch.sh"

SHARDS, RUNS, SEED = 4, 40, 7
# Ten minutes of the seed's flight at 100 Hz, a row a minute: about a second of work in all.
FLIGHT = ["--stop-time", "600", "--step", "0.01", "--output-interval", "60"]

NODE = "schuler0"
PROGRAMS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel")
SEARCH = os.pathsep.join([os.environ.get("PATH", ""), "/usr/sbin", "/sbin"])
# squeue's states of a job that will not run again.
ENDED = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY",
         "BOOT_FAIL", "DEADLINE", "PREEMPTED"}


def why_not():
    """Why a one-node cluster cannot be started on this machine, or None."""
    if os.geteuid() != 0:
        return "the Slurm test starts munged, slurmctld and slurmd, which needs root"
    missing = [p for p in PROGRAMS if shutil.which(p, path=SEARCH) is None]
    if missing:
        return (f"the Slurm test needs {', '.join(missing)}: "
                "apt-get install slurm-wlm munge (.ci/run installs them)")
    return None


def free_ports(n):
    """n TCP ports free on localhost now (the daemons bind them a moment later)."""
    socks = [socket.socket() for _ in range(n)]
    try:
        for s in socks:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


class Cluster:
    """munged, slurmctld and slurmd of one node, everything they keep under `root`."""

    def __init__(self, root):
        self.root = root
        self.exe = {p: shutil.which(p, path=SEARCH) for p in PROGRAMS}
        self.daemons = []  # (name, Popen), in the order started
        self.conf = root / "slurm.conf"
        self.socket = root / "munge.socket"
        (root / "state").mkdir()
        (root / "spool").mkdir()
        (root / "log").mkdir()
        key = root / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o600)
        ctld_port, d_port = free_ports(2)
        self.conf.write_text("\n".join([
            "ClusterName=schulertest",
            "SlurmctldHost=localhost(127.0.0.1)",
            f"SlurmctldPort={ctld_port}",
            f"SlurmdPort={d_port}",
            "SlurmUser=root",
            "SlurmdUser=root",
            "AuthType=auth/munge",
            "CredType=cred/munge",
            f"AuthInfo=socket={self.socket}",
            f"StateSaveLocation={root / 'state'}",
            f"SlurmdSpoolDir={root / 'spool'}",
            f"SlurmctldPidFile={root / 'slurmctld.pid'}",
            f"SlurmdPidFile={root / 'slurmd.pid'}",
            f"SlurmctldLogFile={root / 'log' / 'slurmctld.log'}",
            f"SlurmdLogFile={root / 'log' / 'slurmd.log'}",
            "MailProg=/bin/true",
            # No cgroups (a container may have none to give) and no accounting database.
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "JobAcctGatherType=jobacct_gather/none",
            "AccountingStorageType=accounting_storage/none",
            "JobCompType=jobcomp/none",
            "MpiDefault=none",
            "SwitchType=switch/none",
            "SchedulerType=sched/builtin",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_CPU",
            # The node is as declared here (at least the 2 CPUs a task of the script asks for),
            # whatever the machine's topology.
            "SlurmdParameters=config_overrides",
            "ReturnToService=2",
            # Ended jobs stay listed (squeue --states=all) until the test has read them.
            "MinJobAge=600",
            f"NodeName={NODE} NodeHostname=localhost NodeAddr=127.0.0.1 "
            f"CPUs={max(2, os.cpu_count() or 1)} State=UNKNOWN",
            f"PartitionName=test Nodes={NODE} Default=YES MaxTime=INFINITE State=UP",
            "",
        ]))

    def env(self):
        """This process's environment without any outer Slurm job's variables, on this
        cluster."""
        env = {k: v for k, v in os.environ.items()
               if not k.startswith(("SLURM_", "SBATCH_", "SALLOC_", "SRUN_", "SQUEUE_"))}
        env["SLURM_CONF"] = str(self.conf)
        return env

    def run(self, program, *args, check=True):
        p = subprocess.run([self.exe[program], *args], env=self.env(), capture_output=True,
                           text=True, timeout=60)
        if check:
            assert p.returncode == 0, f"{program} {' '.join(args)}: {p.stderr}\n{self.logs()}"
        return p

    def daemon(self, name, *args):
        out = open(self.root / "log" / f"{name}.out", "wb")
        self.daemons.append((name, subprocess.Popen(
            [self.exe[name], *args], env=self.env(), stdin=subprocess.DEVNULL, stdout=out,
            stderr=subprocess.STDOUT)))
        out.close()

    def wait_for(self, what, ready, timeout=60):
        end = time.monotonic() + timeout
        while not ready():
            dead = [(n, d.returncode) for n, d in self.daemons if d.poll() is not None]
            assert not dead, f"{dead} exited while waiting for {what}\n{self.logs()}"
            assert time.monotonic() < end, f"no {what} after {timeout} s\n{self.logs()}"
            time.sleep(0.2)

    def start(self):
        self.daemon("munged", "--foreground", f"--key-file={self.root / 'munge.key'}",
                    f"--socket={self.socket}", f"--pid-file={self.root / 'munged.pid'}",
                    f"--seed-file={self.root / 'munged.seed'}",
                    f"--log-file={self.root / 'log' / 'munged.log'}")
        self.wait_for("munge socket", self.socket.exists)
        self.daemon("slurmctld", "-D", "-f", str(self.conf))
        self.daemon("slurmd", "-D", "-f", str(self.conf), "-N", NODE)
        self.wait_for(f"idle node {NODE}", lambda: self.run(
            "sinfo", "-h", "-N", "-n", NODE, "-o", "%T", check=False).stdout.strip() == "idle")

    def jobs(self, ids):
        """{job id: (state, start, end)} of every job and array task of `ids`."""
        p = self.run("squeue", "-h", "--states=all", "-j", ",".join(ids), "-o", "%i %T %S %e")
        return {i: (state, start, end)
                for i, state, start, end in (line.split() for line in p.stdout.splitlines())}

    def wait_ended(self, ids, timeout):
        end = time.monotonic() + timeout
        while True:
            jobs = self.jobs(ids)
            # A pending array is one line, 7_[0-3]; its tasks are listed once they start.
            if jobs and all(s in ENDED and "[" not in i for i, (s, _, _) in jobs.items()):
                return jobs
            assert time.monotonic() < end, f"jobs not ended after {timeout} s: {jobs}"
            time.sleep(0.5)

    def stop(self):
        """Cancels whatever still runs here, then stops the daemons, the last started first."""
        if any(n == "slurmctld" and d.poll() is None for n, d in self.daemons):
            self.run("scancel", "--user=root", check=False)
        for name, d in reversed(self.daemons):
            d.terminate()
            try:
                d.wait(timeout=20)
            except subprocess.TimeoutExpired:
                d.kill()
                d.wait()

    def logs(self):
        tails = []
        for f in sorted((self.root / "log").iterdir()):
            tails.append(f"--- {f.name}\n" + "\n".join(f.read_text(errors="replace")
                                                       .splitlines()[-15:]))
        return "\n".join(tails)


@pytest.fixture(scope="module")
def cluster():
    reason = why_not()
    if reason:
        pytest.skip(reason)
    # Not under pytest's tmp_path: munged wants its socket's folders open to all, and a socket
    # path under 108 bytes.
    root = pathlib.Path(tempfile.mkdtemp(prefix="schuler-slurm-"))
    root.chmod(0o755)
    c = Cluster(root)
    try:
        c.start()
        yield c
    finally:
        c.stop()
        shutil.rmtree(root, ignore_errors=True)


def test_the_batch_page_shows_this_script():
    readme = (ROOT / "docs" / "batches.md").read_text()
    assert "examples/slurm_batch.sh" in readme
    assert os.access(SCRIPT, os.X_OK)


@pytest.mark.parametrize("args", [[], ["0", "mc", "london-amsterdam"], ["4", "mc"]])
def test_the_script_refuses_a_bad_command_line_before_it_submits(args, tmp_path):
    p = subprocess.run([str(SCRIPT), *args], cwd=tmp_path, capture_output=True, text=True,
                       timeout=10)
    assert p.returncode == 2
    assert "usage:" in p.stderr and "M DIR SCENARIO" in p.stderr
    assert p.stdout == "" and list(tmp_path.iterdir()) == []


def test_the_slurm_job_array_writes_the_unsharded_batch(cluster, schuler, schuler_bin, fmu_dir,
                                                         tmp_path, assert_same_batch):
    scenario = tmp_path / "short.toml"
    scenario.write_text(
        f'name = "short"\nmission = "london-amsterdam"\n[fmus]\n'
        f'truth = "{fmu_dir / "truth.fmu"}"\nins = "{fmu_dir / "ins.fmu"}"\n'
    )
    work = tmp_path / "work"
    work.mkdir()
    env = cluster.env()
    env["PATH"] = f"{schuler_bin.parent}{os.pathsep}{env['PATH']}"
    p = subprocess.run([str(SCRIPT), str(SHARDS), "mc", str(scenario), "--runs", str(RUNS),
                        "--seed", str(SEED), *FLIGHT],
                       cwd=work, env=env, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    array, merge = p.stdout.split()

    jobs = cluster.wait_ended([array, merge], timeout=300)
    logs = {f.name: f.read_text() for f in work.glob("slurm-*.out")}
    assert set(jobs) == {f"{array}_{k}" for k in range(SHARDS)} | {merge}, jobs
    assert all(s == "COMPLETED" for s, _, _ in jobs.values()), (jobs, logs, cluster.logs())
    # The merge started only when every task had ended.
    t = {i: (datetime.datetime.fromisoformat(a), datetime.datetime.fromisoformat(b))
         for i, (_, a, b) in jobs.items()}
    assert all(t[merge][0] >= t[f"{array}_{k}"][1] for k in range(SHARDS)), jobs
    # Each task flew its own shard: runs k, k + 4, ...
    for k in range(SHARDS):
        part = json.loads((work / "mc" / f"shard-{k}" / "partial.json").read_text())
        assert part["shard"] == [k, SHARDS]
        assert [r["run"] for r in part["runs"]] == list(range(k, RUNS, SHARDS))
    assert f"{RUNS} runs ({RUNS} ok, 0 failed)" in logs[f"slurm-{merge}.out"]

    q = schuler("batch", scenario, "--runs", RUNS, "--seed", SEED, *FLIGHT,
                "--out", tmp_path / "unsharded", "--quiet")
    assert q.returncode == 0, q.stderr
    assert_same_batch(tmp_path / "unsharded", work / "mc" / "all")
