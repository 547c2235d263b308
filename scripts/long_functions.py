#!/usr/bin/env python3
"""Lists functions longer than N lines (default 80) in the project's C++ sources.

  scripts/long_functions.py [N] [folder ...]

A heuristic reader, not a parser: a function is a brace block opened at the end of a line that
looks like a definition (has "(" and does not start with a control keyword), at namespace
level (column 0) or one level in (class bodies, lambdas are not counted separately).
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SKIP = {"build", "tests", ".git"}
CONTROL = re.compile(r"^\s*(if|for|while|switch|else|do|try|catch|namespace|struct|class|enum|union)\b")


def functions(path):
    lines = path.read_text(errors="replace").splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        indent = len(line) - len(line.lstrip())
        if indent <= 2 and "(" in line and line.strip() and not CONTROL.match(line) \
                and not line.lstrip().startswith(("//", "#", "return", ":")):
            # the signature runs to the first line ending in "{" (a definition) or ";" (not)
            k = i
            while k < len(lines) and k < i + 8:
                s = lines[k].rstrip()
                if s.endswith(";") or s.endswith("}"):
                    k = -1
                    break
                if s.endswith("{"):
                    break
                k += 1
            if k >= 0 and k < len(lines) and lines[k].rstrip().endswith("{"):
                depth = 0
                for e in range(k, len(lines)):
                    depth += lines[e].count("{") - lines[e].count("}")
                    if depth <= 0:
                        yield line.split("(")[0].split()[-1], i + 1, e - i + 1
                        i = e
                        break
        i += 1


def main():
    args = sys.argv[1:]
    limit = int(args.pop(0)) if args and args[0].isdigit() else 80
    folders = [ROOT / a for a in args] or [ROOT]
    rows = []
    for folder in folders:
        for p in sorted(folder.rglob("*")):
            if p.suffix not in (".cpp", ".h") or SKIP & set(p.relative_to(ROOT).parts):
                continue
            for name, line, n in functions(p):
                if n > limit:
                    rows.append((n, f"{p.relative_to(ROOT)}:{line}", name))
    for n, where, name in sorted(rows, reverse=True):
        print(f"{n:5d}  {where}  {name}")
    print(f"{len(rows)} functions over {limit} lines")


if __name__ == "__main__":
    main()
