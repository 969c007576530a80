#!/usr/bin/env python3
"""Count the code-line citations of the BADA 3.7 equations of sections 3-5 under include/.

A code-line citation is a line with code before `//` whose comment cites an equation number
("// eq. 3.7-1", "// eq. 3.1-4, 3.8-2"; a range "3.7-9 ... 3.7-12" counts every equation in it).
Each equation must be implemented on exactly one line of the library: one citation at most.

    tools/check-citations.py [INCLUDE_DIR]     exit 1 and list the offenders when one is cited twice
    tools/check-citations.py --list [DIR]      print every citation
    tools/check-citations.py --self-test       the check must report a duplicate and only it
"""
import pathlib
import re
import sys
import tempfile
from collections import defaultdict

EQ = re.compile(r"\b([345])\.(\d+)-(\d+)\b")
RANGE = re.compile(r"\b([345])\.(\d+)-(\d+)\s*(?:…|\.\.\.|to)\s*([345])\.(\d+)-(\d+)\b")


def code_and_comment(line):
    """Split a C++ line into code and its // comment (ignoring // inside string literals)."""
    in_str = False
    i = 0
    while i < len(line) - 1:
        c = line[i]
        if c == '\\' and in_str:
            i += 2
            continue
        if c == '"':
            in_str = not in_str
        elif not in_str and line.startswith("//", i):
            return line[:i], line[i + 2:]
        i += 1
    return line, ""


def citations(comment):
    if "eq." not in comment:
        return []
    out = []
    for m in RANGE.finditer(comment):
        if m.group(1, 2) == m.group(4, 5):
            for k in range(int(m.group(3)), int(m.group(6)) + 1):
                out.append(f"{m.group(1)}.{m.group(2)}-{k}")
    comment = RANGE.sub(" ", comment)
    out += [f"{a}.{b}-{c}" for a, b, c in EQ.findall(comment)]
    return out


def where_cited(root):
    where = defaultdict(list)
    for path in sorted(root.rglob("*.hpp")):
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            code, comment = code_and_comment(line)
            if not code.strip() or not comment:
                continue
            for eq in citations(comment):
                where[eq].append(f"{path.relative_to(root.parent)}:{n}")
    return where


def self_test():
    text = (
        "// a comment-only line citing eq. 3.7-2 does not count\n"
        "inline double a(double h) { return 1.0 - h; }  // eq. 3.7-1\n"
        "inline double b(double h) { return 1.0 - h; }  // eq. 3.7-1\n"
        "inline double c(double h) { return h; }  // eq. 3.9-1 ... 3.9-3, 3.1-4\n"
        'inline const char* d() { return "// eq. 3.1-4"; }\n'
    )
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d) / "include"
        root.mkdir()
        (root / "t.hpp").write_text(text, encoding="utf-8")
        w = where_cited(root)
    expected = {"3.7-1": 2, "3.9-1": 1, "3.9-2": 1, "3.9-3": 1, "3.1-4": 1}
    got = {e: len(v) for e, v in w.items()}
    if got != expected:
        print(f"self-test FAILED: expected {expected}, got {got}")
        return 1
    print("self-test passed: a duplicate, a range, a list, comment-only lines and string literals")
    return 0


def main(argv):
    if "--self-test" in argv:
        return self_test()
    listing = "--list" in argv
    args = [a for a in argv if a != "--list"]
    root = pathlib.Path(args[0] if args else pathlib.Path(__file__).resolve().parent.parent / "include")
    where = where_cited(root)
    key = lambda e: tuple(int(x) for x in re.split(r"[.-]", e))
    twice = {e: w for e, w in where.items() if len(w) > 1}
    for e in sorted(where, key=key):
        if listing or e in twice:
            print(f"eq. {e}: {len(where[e])} code line(s): " + ", ".join(where[e]))
    print(f"{len(where)} equations cited on code lines under {root.name}/; {len(twice)} cited more than once")
    return 1 if twice else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
