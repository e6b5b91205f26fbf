#!/usr/bin/env python3
"""Function length check: no function body in the named folders is longer
than --max lines (doc/design.md: small functions with one job).

  function_length.py [--root DIR] [--max 150] [--list N] FOLDER...

FOLDER is a folder name under source/ and include/valvefsi/ (e.g. fluid
app linear_algebra). A function is a body whose opening brace stands alone
on its line (the project's clang-format style) after a line that closes a
parameter list, i.e. free functions, member functions and constructors;
the length counts the lines from that brace to the matching one. --list N
prints the N longest. Exits 1 when a function is longer than --max.
"""
import argparse
import os
import re
import sys

SIGNATURE_END = re.compile(r"\)\s*(const)?\s*(override)?\s*(final)?\s*"
                           r"(noexcept)?\s*$|^\s*:\s|^\s*,\s")


def functions(path):
    with open(path, errors="replace") as f:
        lines = f.read().split("\n")
    out = []
    i = 0
    while i < len(lines):
        if lines[i].strip() == "{" and i > 0:
            indent = len(lines[i]) - len(lines[i].lstrip())
            # the signature: walk back over the initializer list
            j = i - 1
            while j > 0 and lines[j].strip() == "":
                j -= 1
            prev = lines[j].rstrip()
            is_function = bool(SIGNATURE_END.search(prev)) and not re.match(
                r"^\s*(class|struct|enum|namespace|union)\b", prev)
            # find the matching closing brace at the same indentation
            k = i + 1
            close = " " * indent + "}"
            while k < len(lines) and not (lines[k].rstrip() == close or
                                          lines[k].startswith(close + ";")):
                k += 1
            if is_function:
                # the function's name: the line with the '(' that opens the
                # parameter list
                m = j
                while m > 0 and "(" not in lines[m]:
                    m -= 1
                name = lines[m].strip().split("(")[0]
                out.append((k - i + 1, name, i + 1))
                i = k
        i += 1
    return out


def main():
    p = argparse.ArgumentParser()
    here = os.path.dirname(os.path.abspath(__file__))
    p.add_argument("--root", default=os.path.dirname(os.path.dirname(here)))
    p.add_argument("--max", type=int, default=150)
    p.add_argument("--list", type=int, default=0)
    p.add_argument("folders", nargs="+")
    a = p.parse_args()
    found = []
    for folder in a.folders:
        for top in (os.path.join(a.root, "source", folder),
                    os.path.join(a.root, "include", "valvefsi", folder)):
            if not os.path.isdir(top):
                continue
            for dirpath, _, files in os.walk(top):
                for name in sorted(files):
                    if name.endswith((".cc", ".h")):
                        path = os.path.join(dirpath, name)
                        rel = os.path.relpath(path, a.root)
                        for length, fname, line in functions(path):
                            found.append((length, "%s:%d" % (rel, line), fname))
    found.sort(reverse=True)
    for length, where, fname in found[:a.list]:
        print("%5d  %s  %s" % (length, where, fname))
    long_ones = [f for f in found if f[0] > a.max]
    if long_ones:
        print("FAIL: %d function(s) over %d lines in %s:"
              % (len(long_ones), a.max, ", ".join(a.folders)))
        for length, where, fname in long_ones:
            print("  %5d  %s  %s" % (length, where, fname))
        return 1
    print("%d functions in %s, the longest %d lines (limit %d)"
          % (len(found), ", ".join(a.folders),
             found[0][0] if found else 0, a.max))
    return 0


if __name__ == "__main__":
    sys.exit(main())
