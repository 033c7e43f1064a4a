#!/usr/bin/python3
"""A real, private, single-node Slurm cluster runs the job script `polywall sweep --slurm` writes.

Starts munged (as the munge user, its own key and socket), slurmctld and slurmd (-f on a slurm.conf in a
temporary folder, free ports and a cluster name of its own, so two runs of this test on one machine do
not meet), with MaxArraySize=4. Submits the sweep's sweep.sbatch for 12 short runs in 6 shards, which
polywall must split into two job arrays (it asks scontrol for MaxArraySize) and one merge job, waits for
the merge job and checks that its results.csv is byte for byte the one a local run writes. Then a sweep
whose shard 2 cannot write one of its runs: the merge job must end (not stay pending) with a failure that
names shard 2/6. Stops only the daemons it started, by pid, and removes its folder. Daemons that do not
start fail the test with their logs.

usage: slurm_cluster_test.py POLYWALL SWEEP.json
"""
import json
import os
import pwd
import shutil
import socket
import subprocess
import sys
import tempfile
import time

START_TIMEOUT = 60    # seconds for the daemons to come up and the node to be idle
JOBS_TIMEOUT = 240    # seconds for the array and the merge job, on a loaded 2-core machine


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("", 0))
        return s.getsockname()[1]


class Cluster:
    def __init__(self):
        self.dir = tempfile.mkdtemp(prefix="polywall-slurm-")
        os.chmod(self.dir, 0o755)  # munged, as munge, must reach its folder inside
        self.procs = []
        self.env = dict(os.environ, SLURM_CONF=os.path.join(self.dir, "slurm.conf"))
        self.host = socket.gethostname()

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def logs(self):
        out = []
        for name in ["munged.out", "munge/munged.log", "slurmctld.out", "slurmctld.log", "slurmd.out", "slurmd.log",
                     "cluster/slurm"]:
            p = self.path(name)
            files = [os.path.join(p, f) for f in sorted(os.listdir(p))] if os.path.isdir(p) else [p]
            for f in files:
                if os.path.isfile(f):
                    with open(f, errors="replace") as fh:
                        out.append(f"--- {f}\n{fh.read()[-4000:]}")
        for proc, name in self.procs:
            if proc.poll() is not None:
                out.append(f"--- {name} exited with {proc.returncode}")
        return "\n".join(out)

    def fail(self, what):
        print(f"FAIL: {what}\n{self.logs()}", file=sys.stderr)
        raise SystemExit(1)

    def start_munge(self):
        munge = pwd.getpwnam("munge")
        d = self.path("munge")
        os.mkdir(d)
        os.chmod(d, 0o711)  # clients reach the socket inside; only munge lists or writes it
        key = os.path.join(d, "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        for p in (d, key):
            os.chown(p, munge.pw_uid, munge.pw_gid)
        # Every path munged uses is given below, so it needs no /run/munge (nor touches the system's munged).
        self.socket = os.path.join(d, "munge.socket")
        cmd = ["setpriv", f"--reuid={munge.pw_uid}", f"--regid={munge.pw_gid}", "--clear-groups",
               "munged", "--foreground", f"--key-file={key}", f"--socket={self.socket}",
               f"--pid-file={d}/munged.pid", f"--log-file={d}/munged.log", f"--seed-file={d}/munged.seed"]
        self.spawn(cmd, "munged")
        self.wait_for(lambda: os.path.exists(self.socket), "munged's socket")

    def write_conf(self):
        name = f"pw{os.getpid()}x{int(time.time()) % 100000}"
        conf = f"""ClusterName={name}
SlurmctldHost={self.host}
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.socket}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmUser=root
SlurmdUser=root
StateSaveLocation={self.path("state")}
SlurmdSpoolDir={self.path("spool")}
SlurmctldPidFile={self.path("slurmctld.pid")}
SlurmdPidFile={self.path("slurmd.pid")}
SlurmctldLogFile={self.path("slurmctld.log")}
SlurmdLogFile={self.path("slurmd.log")}
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
SchedulerType=sched/backfill
MaxArraySize=4
NodeName={self.host} CPUs={os.cpu_count()} State=UNKNOWN
PartitionName=sweeps Nodes={self.host} Default=YES MaxTime=INFINITE State=UP
"""
        os.mkdir(self.path("state"))
        os.mkdir(self.path("spool"))
        with open(self.path("slurm.conf"), "w") as f:
            f.write(conf)

    def spawn(self, cmd, name):
        log = open(self.path(f"{name}.out"), "w")
        self.procs.append((subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=self.env), name))

    def wait_for(self, ready, what, timeout=START_TIMEOUT):
        end = time.time() + timeout
        while not ready():
            for proc, name in self.procs:
                if proc.poll() is not None:
                    self.fail(f"{name} exited while waiting for {what}")
            if time.time() > end:
                self.fail(f"timed out after {timeout} s waiting for {what}")
            time.sleep(0.2)

    def run(self, cmd, check=True):
        r = subprocess.run(cmd, env=self.env, capture_output=True, text=True)
        if check and r.returncode != 0:
            self.fail(f"{' '.join(cmd)} exited {r.returncode}:\n{r.stdout}{r.stderr}")
        return r

    def node_idle(self):
        r = self.run(["sinfo", "-h", "-N", "-o", "%T"], check=False)
        return r.returncode == 0 and r.stdout.strip().startswith("idle")

    def start(self):
        self.start_munge()
        self.write_conf()
        conf = self.path("slurm.conf")
        self.spawn(["slurmctld", "-D", "-i", "-f", conf], "slurmctld")
        self.spawn(["slurmd", "-D", "-f", conf, "-N", self.host], "slurmd")
        self.wait_for(self.node_idle, "the node to be idle")

    def stop(self):
        for proc, _ in reversed(self.procs):
            if proc.poll() is None:
                proc.terminate()
        for proc, _ in reversed(self.procs):
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        shutil.rmtree(self.dir, ignore_errors=True)


def submit(cluster, polywall, sweep, out):
    """Plans the sweep in 6 shards and submits it; returns the array job ids and the merge job id."""
    r = cluster.run([polywall, "sweep", sweep, "--out", out, "--slurm", "6", "--submit"])
    if "6 shards in 2 job array(s) of at most 4 tasks" not in r.stdout:
        cluster.fail(f"expected 6 shards in 2 arrays of at most 4 (MaxArraySize from scontrol):\n{r.stdout}{r.stderr}")
    for line in r.stdout.splitlines():
        if line.startswith("submitted array job(s)"):
            words = line.split()
            return words[3:words.index("(6")], words[-1]
    cluster.fail(f"no job ids in:\n{r.stdout}")


def wait_for_queue(cluster, merge):
    def empty():
        q = cluster.run(["squeue", "-h", "-o", "%i %T %r"])
        if "DependencyNeverSatisfied" in q.stdout:
            cluster.fail(f"the merge job {merge} can never run:\n{q.stdout}")
        return q.stdout.strip() == ""
    cluster.wait_for(empty, "the arrays and the merge job to end", JOBS_TIMEOUT)


def main():
    polywall, sweep = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    cluster = Cluster()
    try:
        cluster.start()
        local = cluster.path("local")
        cluster.run([polywall, "sweep", sweep, "--out", local, "--quiet"])
        out = cluster.path("cluster")
        arrays, merge = submit(cluster, polywall, sweep, out)
        if len(arrays) != 2:
            cluster.fail(f"expected two array jobs, got {arrays}")
        wait_for_queue(cluster, merge)
        for k in range(6):
            if not os.path.exists(os.path.join(out, "slurm", f"shard-{k}.log")):
                cluster.fail(f"no log of shard {k} under {out}/slurm/")
        got = os.path.join(out, "results.csv")
        if not os.path.exists(got):
            cluster.fail("the merge job wrote no results.csv")
        with open(got, "rb") as a, open(os.path.join(local, "results.csv"), "rb") as b:
            cluster_bytes, local_bytes = a.read(), b.read()
        if cluster_bytes != local_bytes or len(local_bytes.splitlines()) != 13:
            cluster.fail(f"results.csv differs:\n--- cluster\n{cluster_bytes.decode()}\n--- local\n{local_bytes.decode()}")
        print(f"ok: array jobs {' '.join(arrays)} (6 shards, MaxArraySize 4) and merge job {merge}; results.csv "
              f"identical ({len(local_bytes)} bytes, 12 runs)")

        # Shard 2 fails: a file stands where its run 8's folder must go (runs/<2 hex>/<id>/).
        failing = cluster.path("failing")
        cluster.run([polywall, "sweep", sweep, "--out", failing, "--slurm", "6", "--quiet"])
        with open(os.path.join(failing, "plan.json")) as f:
            run = json.load(f)["runs"][8]
        blocker = os.path.join(failing, "runs", run["run_id"][:2], run["run_id"])
        os.makedirs(os.path.dirname(blocker), exist_ok=True)
        with open(blocker, "w") as f:
            f.write("not a folder\n")
        arrays, merge = submit(cluster, polywall, sweep, failing)
        wait_for_queue(cluster, merge)
        with open(os.path.join(failing, "slurm", "merge.log"), errors="replace") as f:
            log = f.read()
        if "1 of 12 runs are missing" not in log or "(shards 2/6)" not in log or "indices 8" not in log:
            cluster.fail(f"the merge job's log does not name shard 2/6 and run 8:\n{log}")
        if os.path.exists(os.path.join(failing, "results.csv")):
            cluster.fail("a merge with a run missing wrote results.csv")
        print(f"ok: with shard 2 failing, merge job {merge} ended naming it: {log.strip()}")
    finally:
        cluster.stop()


if __name__ == "__main__":
    main()
