#!/usr/bin/env python3
"""Two checks of the BADA 3.7 equations of sections 3-5 under include/.

1. Citations. A code-line citation is a line with code before `//` whose comment cites an equation
   number ("// eq. 3.7-1", "// eq. 3.1-4, 3.8-2"; a range "3.7-9 ... 3.7-12" counts every equation
   in it). Each equation must be implemented on exactly one line of the library: one citation at most.
2. Constants. The physical constants of the equations (badatp::constants of model/units.hpp, and
   generic::p_exponent of model/atmosphere.hpp) are used only in their home headers: the headers of
   include/badatp/model/ whose equations contain them (HOMES below). A use elsewhere recomputes part
   of an equation outside its one implementation. A use is `constants::NAME` (`generic::p_exponent`),
   or NAME unqualified where `using namespace constants;` (`using namespace generic;`, namespace
   generic) or `using constants::NAME;` is in force and no local declaration of NAME hides it;
   comments, string literals and members (`air.p0`) are not uses.

    tools/check-citations.py [--allow FILE] [INCLUDE_DIR]
        exit 1 and list the offenders: an equation cited twice, a constant used outside its homes
        (unless FILE allows it: lines "<path> <constant> <reason>", # comments; an entry that
        matches no use fails too, so that fixed uses leave the list), a home header that is missing
    tools/check-citations.py --list [DIR]      print every citation and every use of a constant
    tools/check-citations.py --self-test       the checks must report the planted offenders and only them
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


# ------------------------------------------------------------------- constants and their homes

MODEL = "badatp/model/"
#: The header that defines the constants of each namespace (a home of every constant of it).
DEFINED_IN = {"constants": MODEL + "units.hpp", "generic": MODEL + "atmosphere.hpp"}
#: constant: (its namespace, the equations of the manual that contain it, the headers of model/ that
#: implement those equations: its homes besides the header that defines it).
HOMES = {
    "g0": ("constants", "3.1-1, 3.1-4, 3.1-5 ... 3.1-8, the pressure laws of 3.2, 3.6-1, 3.6-6 (W = m g0), "
           "3.8-2, 5.3-1", ("atmosphere", "control", "energy_share", "aerodynamics", "envelope")),
    "R": ("constants", "3.1-5 ... 3.1-8, the pressure laws of 3.2, 3.2-6/7/9, 3.2-10/11, 3.2-17 and 3.2-20 "
          "(a = sqrt(gamma R T))", ("atmosphere", "energy_share", "airspeed")),
    "gamma": ("constants", "3.1-5 ... 3.1-8, 3.2-10/11, 3.2-14, 3.2-17, 3.2-20",
              ("atmosphere", "energy_share", "airspeed")),
    "kappa_T": ("constants", "3.1-5 ... 3.1-8 (below the tropopause), the temperature and pressure laws of 3.2, "
                "3.2-18", ("atmosphere", "energy_share")),
    "T0": ("constants", "3.2-2, the pressure law of 3.2, 3.2-18, 3.2-20 (a0 = sqrt(gamma R T0))",
           ("atmosphere", "airspeed")),
    "T_trop": ("constants", "3.2-4, the pressure law above the tropopause", ("atmosphere",)),
    "p0": ("constants", "the pressure law of 3.2, 3.2-12, 3.2-13, 3.2-19, 3.2-20 (delta = p / p0)",
           ("atmosphere", "airspeed")),
    "rho0": ("constants", "3.2-12, 3.2-13", ("airspeed",)),
    "rho0_printed": ("constants", "3.2-8 (its definition)", ()),
    "mu": ("constants", "3.2-12, 3.2-13 (3.2-14 defines it)", ("airspeed",)),
    "h_trop_isa": ("constants", "3.2-1", ("atmosphere",)),
    "p_exponent": ("generic", "the pressure law of 3.2 below the tropopause, 3.2-18, 3.2-19", ("atmosphere",)),
}


def homes(name):
    """The headers (relative to the include directory) where a constant may be used."""
    ns, _, own = HOMES[name]
    return {DEFINED_IN[ns]} | {f"{MODEL}{h}.hpp" for h in own}


def blank_comments_and_strings(text):
    """The text with its comments and string and character literals blanked (line breaks kept).
    Raw string literals are not recognised (the headers have none)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):  # not a digit separator
            j = i + 1
            while j < n and text[j] not in (c, "\n"):
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
        else:
            out.append(c)
            i += 1
            continue
        out.append(re.sub(r"[^\n]", " ", text[i:j]))
        i = j
    return "".join(out)


TOKEN = re.compile(r"[A-Za-z_]\w*|\d[\w.']*|::|->|\S")
#: Words that may precede an expression: NAME after one of them is used, not declared.
NOT_A_TYPE = {"return", "case", "throw", "else", "do", "co_return", "co_yield", "co_await", "sizeof", "alignof",
              "new", "delete", "and", "or", "not", "typeid", "decltype", "operator", "goto"}


def tokens(text):
    """(token, line) of a header's code."""
    for n, line in enumerate(blank_comments_and_strings(text).splitlines(), 1):
        for t in TOKEN.findall(line):
            yield t, n


def qualified_name(toks, i):
    """The name a::b::c starting at toks[i], and the index after it."""
    parts = []
    while i < len(toks) and re.match(r"[A-Za-z_]", toks[i][0]):
        parts.append(toks[i][0])
        if i + 1 < len(toks) and toks[i + 1][0] == "::":
            i += 2
        else:
            i += 1
            break
    return parts, i


class Scopes:
    """The braces open at a point of a header: per scope, the constants made visible unqualified
    (namespace generic; using-directives and using-declarations), the local names that hide them, and
    whether it is the namespace that holds them (where declaring one defines it, hiding nothing)."""

    def __init__(self):
        self.stack = [(set(), set(), set())]  # (visible, declared, held) per scope, innermost last
        self.pending = set()  # parameters and template parameters: declared in the next scope
        self.opens = set()  # the constants of the namespace that the next scope opens
        self.parens = 0  # ( open

    def visible(self, name):
        return any(name in v for v, _, _ in self.stack) and not any(name in d for _, d, _ in self.stack)

    def declare(self, name):
        if self.parens:
            self.pending.add(name)
        elif name not in self.stack[-1][2]:
            self.stack[-1][1].add(name)

    def bracket(self, t):
        if t == "{":
            self.stack.append((set(self.opens), self.pending, self.opens))
            self.opens, self.pending = set(), set()
        elif t == "}" and len(self.stack) > 1:
            self.stack.pop()
        elif t == "(":
            self.parens += 1
        elif t == ")" and self.parens:
            self.parens -= 1
        elif t == ";" and not self.parens:
            self.opens, self.pending = set(), set()


IDENT = re.compile(r"[A-Za-z_]")
#: What follows a declared name: `double R = ...`, `double R;`, `(double R, ...)`, `double R{...}`.
AFTER_DECLARED = {"=", ";", ",", ")", "{", "(", "["}


def names_of(namespace):
    """The constants of a namespace named by its last component ("badatp::constants": constants)."""
    return {c for c, (ns, _, _) in HOMES.items() if namespace and namespace[-1] == ns}


def template_parameters(toks, i, sc):
    """Skip the list `template <...>` at toks[i] ('<'), declaring its parameters in the next scope;
    the index after it."""
    depth = 0
    while i < len(toks):
        t = toks[i][0]
        if t == "<":
            depth += 1
        elif t == ">":
            depth -= 1
            if depth == 0:
                return i + 1
        elif t in HOMES and IDENT.match(toks[i - 1][0]) and toks[i + 1][0] in (",", ">", "="):
            sc.pending.add(t)
        i += 1
    return i


def using(toks, i, sc):
    """`using namespace N;` or `using N::NAME;` at toks[i]: what it makes visible; the index after
    the name (an alias `using NAME = ...` is a declaration, left to the caller)."""
    if toks[i + 1][0] == "namespace":
        name, j = qualified_name(toks, i + 2)
        sc.stack[-1][0].update(names_of(name))
        return j
    name, j = qualified_name(toks, i + 1)
    if len(name) > 1 and name[-1] in names_of(name[:-1]):
        sc.stack[-1][0].add(name[-1])
    return j


def constant_uses(text):
    """[(line, constant)] of a header: every use of a constant of HOMES (module docstring)."""
    toks = list(tokens(text)) + [("", 0), ("", 0)]
    sc = Scopes()
    uses = set()
    i = 0
    while i < len(toks) - 2:
        t, n = toks[i]
        prev, nxt = (toks[i - 1][0] if i else ""), toks[i + 1][0]
        if t == "namespace" and prev != "using":
            name, i = qualified_name(toks, i + 1)
            if toks[i][0] == "{":
                sc.opens = names_of(name)
            continue
        if t == "using" and toks[i + 2][0] != "=":
            i = using(toks, i, sc)
            continue
        if t == "template" and nxt == "<":
            i = template_parameters(toks, i + 1, sc)
            continue
        if t in ("{", "}", "(", ")", ";"):
            sc.bracket(t)
        elif t in HOMES and prev not in (".", "->"):
            if prev == "::":
                if i >= 2 and toks[i - 2][0] == HOMES[t][0]:
                    uses.add((n, t))
            elif IDENT.match(prev) and prev not in NOT_A_TYPE and nxt in AFTER_DECLARED:
                sc.declare(t)
            elif sc.visible(t):
                uses.add((n, t))
        i += 1
    return sorted(uses)


def uses_outside_homes(root):
    """Every use of a constant under root: [(file, line, constant, at home)]; file as
    'include/badatp/...'."""
    out = []
    for path in sorted(root.rglob("*.hpp")):
        rel = path.relative_to(root).as_posix()
        shown = path.relative_to(root.parent).as_posix()
        for n, name in constant_uses(path.read_text(encoding="utf-8")):
            out.append((shown, n, name, rel in homes(name)))
    return out


def read_allow(path):
    """The allow-list: {(file, constant): (line of the list, reason)}; ValueError for a line without
    a reason or an unknown constant."""
    allow = {}
    for k, line in enumerate(pathlib.Path(path).read_text(encoding="utf-8").splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        parts = line.split(None, 2)
        if len(parts) < 3 or parts[1] not in HOMES:
            raise ValueError(f"{path}:{k}: expected '<file> <constant> <reason>' with a constant of "
                             f"{', '.join(HOMES)}, got '{line}'")
        allow[(parts[0], parts[1])] = (k, parts[2])
    return allow


def check_constants(root, allow_path, listing):
    """Report the uses outside the homes that the allow-list does not name, the allow-list's entries
    that match no use, and home headers that do not exist; True when there are any."""
    allow = read_allow(allow_path) if allow_path else {}
    uses = uses_outside_homes(root)
    matched, offenders = set(), []
    for f, n, name, home in uses:
        key = (f, name)
        if not home and key in allow:
            matched.add(key)
        if listing or (not home and key not in allow):
            mark = "home" if home else ("allowed" if key in allow else "OUTSIDE ITS HOMES")
            print(f"{f}:{n}: {HOMES[name][0]}::{name}: {mark}"
                  + ("" if home else f" ({', '.join(sorted(h[len(MODEL):] for h in homes(name)))})"))
        if not home and key not in allow:
            offenders.append(key)
    stale = [(k, v) for k, v in allow.items() if k not in matched]
    for (f, name), (k, _) in stale:
        print(f"{allow_path}:{k}: '{f} {name}': {f} no longer uses {name} outside its homes: remove the line")
    outside = [u for u in uses if not u[3]]
    print(f"{len(uses)} uses of the constants under {root.name}/; {len(outside)} outside their homes "
          f"({len(outside) - len(offenders)} allowed by the allow-list), {len(stale)} stale allow-list entries")
    return bool(offenders or stale)


def check_homes(root):
    """Report the home headers of HOMES that do not exist under root; True when there are any."""
    missing = sorted({h for c in HOMES for h in homes(c) if not (root / h).is_file()})
    for h in missing:
        print(f"{root.name}/{h}: a home header of HOMES (tools/check-citations.py) does not exist: update HOMES")
    return bool(missing)


def self_test_citations():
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
        return False
    print("self-test passed: a duplicate, a range, a list, comment-only lines and string literals")
    return True


#: The self-test's headers: the homes of the constants and a header with planted uses ("// use"
#: marks the lines that must be reported, with the constants they use).
SELF_TEST_HEADERS = {
    "badatp/model/units.hpp": (
        "namespace badatp {\n"
        "namespace constants {\n"
        "inline constexpr double g0 = 9.80665;\n"
        "inline constexpr double R = 287.05287;\n"
        "inline constexpr double kappa_T = -0.0065;\n"
        "inline constexpr double mu = (1.4 - 1.0) / 1.4;\n"
        "}  // namespace constants\n"
        "}  // namespace badatp\n"),
    "badatp/model/atmosphere.hpp": (
        "namespace badatp::generic {\n"
        "inline constexpr double p_exponent = -constants::g0 / (constants::kappa_T * constants::R);\n"
        "inline double t(double h) { using namespace constants; return 288.15 + kappa_T * h; }\n"
        "inline double p(double h) { return std::pow(t(h) / 288.15, p_exponent); }\n"
        "}  // namespace badatp::generic\n"),
    "badatp/air/planted.hpp": (
        "namespace badatp {\n"
        "inline double a(double h) { return constants::kappa_T * h; }  // use kappa_T\n"
        "inline double b(double h) {\n"
        "  using namespace constants;\n"
        "  return g0 * h + mu;  // use g0 mu (constants::R in a comment is not)\n"
        "}\n"
        "inline double c(double p) { return std::pow(p, generic::p_exponent); }  // use p_exponent\n"
        "inline double d(const Air& air) { return air.p0 + air->R + units::g0; }  // members, another namespace\n"
        'inline const char* e() { return "constants::g0"; }\n'
        "inline double f(double g0, double R) { return g0 * R; }  // no using in force\n"
        "inline double k(double h) {\n"
        "  using namespace badatp::constants;\n"
        "  const double R = 2.0 * h;  // a local R hides constants::R\n"
        "  return R * h;\n"
        "}\n"
        "template <class R> R m(R x) { using namespace constants; return x * kappa_T; }  // use kappa_T\n"
        "inline double n(double mu) { using namespace constants; return mu * 2.0; }  // a parameter hides mu\n"
        "namespace generic {\n"
        "inline double q(double x) { return x * p_exponent; }  // use p_exponent\n"
        "}  // namespace generic\n"
        "inline double s(double x) { using constants::R; return x * R; }  // use R\n"
        "inline double u(double p0, double g0) { return p0 * g0; }  // the usings' scopes have ended\n"
        "}  // namespace badatp\n"),
}


def self_test_constants():
    planted = "include/badatp/air/planted.hpp"
    text = SELF_TEST_HEADERS["badatp/air/planted.hpp"]
    expected = {(planted, n, c) for n, line in enumerate(text.splitlines(), 1) if "// use " in line
                for c in line.split("// use ", 1)[1].split(" (")[0].split()}
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d) / "include"
        for rel, text in SELF_TEST_HEADERS.items():
            (root / rel).parent.mkdir(parents=True, exist_ok=True)
            (root / rel).write_text(text, encoding="utf-8")
        uses = uses_outside_homes(root)
        allow = pathlib.Path(d) / "allow.txt"
        allow.write_text(f"# comment\n{planted} g0 a reason\n{planted} T0 fixed since: stale\n", encoding="utf-8")
        got_allow = {(f, c) for f, _, c, home in uses if not home} - {(planted, "g0")}
        print("self-test: the check with an allow-list of one use and one stale entry:")
        failed = check_constants(root, allow, False)
    got = {(f, n, c) for f, n, c, home in uses if not home}
    home_uses = {(f, c) for f, _, c, home in uses if home}
    ok = True
    if got != expected:
        print(f"self-test FAILED: expected the uses outside the homes {sorted(expected)}, got {sorted(got)}")
        ok = False
    if home_uses != {("include/badatp/model/atmosphere.hpp", c) for c in ("g0", "kappa_T", "R", "p_exponent")}:
        print(f"self-test FAILED: the home uses in atmosphere.hpp not found as such: {sorted(home_uses)}")
        ok = False
    if not failed or (planted, "g0") in got_allow:
        print("self-test FAILED: the allow-list's stale entry passed")
        ok = False
    if ok:
        print("self-test passed: qualified and unqualified uses outside the homes reported; uses at home, "
              "in comments, strings, members, other namespaces and hidden by local names not")
    return ok


def self_test():
    ok = self_test_citations()
    ok = self_test_constants() and ok
    return 0 if ok else 1


def check_citations(root, listing):
    """Report the equations cited on more than one code line; True when there are any."""
    where = where_cited(root)
    key = lambda e: tuple(int(x) for x in re.split(r"[.-]", e))
    twice = {e: w for e, w in where.items() if len(w) > 1}
    for e in sorted(where, key=key):
        if listing or e in twice:
            print(f"eq. {e}: {len(where[e])} code line(s): " + ", ".join(where[e]))
    print(f"{len(where)} equations cited on code lines under {root.name}/; {len(twice)} cited more than once")
    return bool(twice)


def main(argv):
    if "--self-test" in argv:
        return self_test()
    listing = "--list" in argv
    args = [a for a in argv if a != "--list"]
    allow = None
    if "--allow" in args:
        k = args.index("--allow")
        if k + 1 >= len(args):
            print("check-citations.py: --allow needs a file")
            return 2
        allow = args[k + 1]
        del args[k:k + 2]
    root = pathlib.Path(args[0] if args else pathlib.Path(__file__).resolve().parent.parent / "include")
    failed = check_citations(root, listing)
    try:
        failed = check_constants(root, allow, listing) or failed
        failed = check_homes(root) or failed
    except (OSError, ValueError) as e:
        print(f"check-citations.py: {e}")
        return 2
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
