"""Checks run.json's peak private memory (peak_private_memory_MB_total:
VmHWM less the resident pages of mapped files and shared memory) against a
measurement from outside the process: the largest RssAnon of
/proc/<pid>/status, sampled every few milliseconds while the serial run
lasts. The two must agree to --tolerance (relative) plus --slack MB, and
the private peak must lie below the whole peak (peak_memory_MB_total) by
at least --min-shared MB (the shared libraries' pages that it leaves out).

Usage: private_memory.py --exe EXE --prm PRM --output-dir DIR [--set S ...] (serial)
"""
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import scene_arguments, scene_command  # noqa: E402


def rss_anon_kb(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("RssAnon:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--tolerance", type=float, default=0.1)
    p.add_argument("--slack", type=float, default=5.0)
    p.add_argument("--min-shared", type=float, default=50.0)
    a = p.parse_args()
    if a.np != 1:
        raise SystemExit("private_memory.py samples one process: --np must be 1")
    cmd = scene_command(a.exe, a.prm, a.set + ["Scene/Verbosity=quiet", "Output/Format=none"],
                        a.output_dir)
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    sampled = 0
    while proc.poll() is None:
        sampled = max(sampled, rss_anon_kb(proc.pid))
        time.sleep(0.003)
    if proc.returncode != 0:
        raise SystemExit("FAIL the run exited with %d" % proc.returncode)
    run = json.load(open(os.path.join(a.output_dir, "run.json")))
    private = run["peak_private_memory_MB_total"]
    whole = run["peak_memory_MB_total"]
    outside = sampled / 1024.0
    ok = abs(private - outside) <= a.tolerance * outside + a.slack
    print("%s private peak %.1f MB (run.json) against the largest RssAnon sampled "
          "from outside %.1f MB (tolerance %.0f %% + %.0f MB)"
          % ("PASS" if ok else "FAIL", private, outside, 100 * a.tolerance, a.slack))
    below = whole - private >= a.min_shared
    print("%s whole peak %.1f MB exceeds the private one by %.1f MB (at least %.0f)"
          % ("PASS" if below else "FAIL", whole, whole - private, a.min_shared))
    sys.exit(0 if ok and below else 1)


if __name__ == "__main__":
    main()
