#!/usr/bin/env python3
"""What a scene builds: `valvefsi --validate` prints one line per component
(its fields, DoFs and mode, as decided in connect() and setup()). Each
--expect "COMPONENT|TEXT" requires the line of COMPONENT to contain TEXT;
each --absent "COMPONENT" requires that the scene has no such component."""
import argparse
import subprocess
import sys


def report(exe, prm, sets):
    cmd = [exe, "--validate"]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd + [prm], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)
    lines = {}
    for line in proc.stdout.splitlines():
        if line.startswith("  ") and ": " in line:
            name, text = line.strip().split(": ", 1)
            lines[name] = text
    return proc.returncode, proc.stdout, lines


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exe", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--expect", action="append", default=[])
    p.add_argument("--absent", action="append", default=[])
    a = p.parse_args()
    code, out, lines = report(a.exe, a.prm, a.set)
    ok = code == 0
    if not ok:
        print("FAIL --validate exited with %d:\n%s" % (code, out))
    for spec in a.expect:
        name, text = spec.split("|", 1)
        good = text in lines.get(name, "")
        ok = ok and good
        print("%s %s: '%s' in '%s'" % ("PASS" if good else "FAIL", name, text,
                                        lines.get(name, "(no such component)")))
    for name in a.absent:
        good = name not in lines
        ok = ok and good
        print("%s no component '%s'" % ("PASS" if good else "FAIL", name))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
