"""Shared helpers of the benchmark drivers in contrib/bench/: run valvefsi,
collect run.json and functionals.csv, take medians of repeated runs, and
write Markdown tables."""
import csv
import json
import os
import shutil
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXE = os.environ.get("VALVEFSI_EXE", os.path.join(ROOT, "build", "valvefsi"))
MPIEXEC = os.environ.get("VALVEFSI_MPIEXEC", "mpirun")
WORK = os.environ.get("VALVEFSI_BENCH_DIR", os.path.join(ROOT, "output", "bench"))


def option(name, default):
    """The integer after command-line option NAME, or DEFAULT."""
    return int(sys.argv[sys.argv.index(name) + 1]) if name in sys.argv else default


def run(prm, sets, outdir, np_=1, allow_diverged=False, timeout=None):
    """One run; returns (run.json dict, list of csv rows). With
    allow_diverged, a run that stops as 'diverged' (run.json written) is
    returned too; its info["status"] says so. A run longer than timeout
    seconds is stopped and returns (None, [])."""
    if os.path.isdir(outdir):
        shutil.rmtree(outdir)
    cmd = ([MPIEXEC, "-np", str(np_)] if np_ > 1 else []) + [EXE, "--output-dir", outdir]
    for s in sets + ["Scene/Verbosity=quiet", "Output/Format=none"]:
        cmd += ["--set", s]
    cmd.append(prm)
    try:
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, []
    diverged = False
    if proc.returncode != 0 and allow_diverged:
        try:
            diverged = json.load(open(os.path.join(outdir, "run.json"))).get(
                "status") == "diverged"
        except (OSError, ValueError):
            diverged = False
    if proc.returncode != 0 and not diverged:
        sys.stderr.write(proc.stdout)
        raise SystemExit("benchmark run failed: " + " ".join(cmd))
    info = json.load(open(os.path.join(outdir, "run.json")))
    with open(os.path.join(outdir, "functionals.csv")) as f:
        rows = list(csv.DictReader(f))
    return info, rows


def run_median(prm, sets, outdir, np_=1, repeats=3, max_repeat_time=30.0):
    """Repeat a run (while it is shorter than max_repeat_time seconds) and
    return the run with the median wall time, plus all wall times."""
    results = []
    for r in range(repeats):
        info, rows = run(prm, sets, outdir + "-r%d" % r, np_)
        results.append((info["wall_time"], info, rows))
        if info["wall_time"] > max_repeat_time:
            break
    results.sort(key=lambda x: x[0])
    wall, info, rows = results[len(results) // 2]
    return info, rows, [x[0] for x in results]


def phase(info, name):
    return info["wall_time_per_phase"].get(name, 0.0)


def outflow_summary(rows):
    """Of a moving-lumen run: the outflow rate's maximum, its mean over the
    run (trapezoidal rule on the steps taken, divided by the end time) and
    the mass balance max |Q_in + Q_out + dV/dt| / max |dV/dt| over the steps."""
    t = [float(r["time"]) for r in rows]
    q = [float(r["Q(outflow)"]) for r in rows]
    mean = sum(0.5 * (q[i] + q[i - 1]) * (t[i] - t[i - 1]) for i in range(1, len(t))) / t[-1]
    balance = max(abs(float(r["Q(inflow)"]) + float(r["Q(outflow)"]) + float(r["dV_dt"]))
                  for r in rows) / max(abs(float(r["dV_dt"])) for r in rows)
    return max(q), mean, balance


def coupling_limit_steps(info, rows):
    """Steps whose coupling passes stopped at Scene/Coupling/Iterations."""
    limit = int(info["parameters"]["Scene"]["Coupling"]["Iterations"])
    return sum(1 for r in rows if int(r["coupling_passes"]) >= limit)


def write_doc(name, md):
    """Write the Markdown page doc/benchmarks/NAME and say so."""
    path = os.path.join(ROOT, "doc", "benchmarks", name)
    with open(path, "w") as f:
        f.write(md)
    print("wrote " + path)


def table(header, rows):
    out = "| " + " | ".join(header) + " |\n"
    out += "|" + "|".join("---" for _ in header) + "|\n"
    for r in rows:
        out += "| " + " | ".join(str(c) for c in r) + " |\n"
    return out


def machine():
    try:
        cpu = [l for l in open("/proc/cpuinfo") if l.startswith("model name")][0]
        cpu = cpu.split(":", 1)[1].strip()
    except Exception:  # noqa: BLE001
        cpu = "unknown CPU"
    return "%s, %d cores" % (cpu, os.cpu_count() or 0)
