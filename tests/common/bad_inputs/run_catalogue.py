#!/usr/bin/env python3
"""The bad-input catalogue (issue 15): every case of cases.txt must be refused as the project
promises: exit 2, exactly one line on stderr ("orchard-bench: error: ..." naming the file and line
or key, or the flag), nothing on stdout that claims success, and its output folder absent or empty.

    run_catalogue.py BIN [-k SUBSTRING]   # from the source root; -k runs the cases whose name has it
    OB_CATALOGUE_VERBOSE=1 run_catalogue.py BIN   # also prints every case's error line

cases.txt holds blocks, one per case, separated by blank lines ('#' lines are comments):

    == NAME
    file NAME BYTES     a file of the case folder: NAME a path ('quotes' optional, \\xNN a byte),
                        BYTES a Python bytes expression
    sparse NAME SIZE    a sparse file of SIZE bytes (a file too large to read, cheaply)
    copy NAME SRC       a copy of SRC (relative to the source root)
    cmd ARGS...         the orchard-bench arguments, split as a shell would; \\xNN makes a byte
    expect TEXT         a substring of the error line (after "orchard-bench: error: ")

In NAME, BYTES, ARGS and TEXT, {tmp} is the case folder, {out} the output folder the command
must leave absent or empty, {root} the source root (absolute).
"""
import concurrent.futures
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.getcwd()


def parse(path):
    cases, case = [], None
    with open(path, encoding="utf-8") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            if line.startswith("== "):
                case = {"name": line[3:].strip(), "line": lineno, "files": [], "cmd": None, "expect": []}
                cases.append(case)
                continue
            if case is None:
                sys.exit(f"{path}:{lineno}: expected '== NAME' before '{line}'")
            word, _, rest = line.partition(" ")
            if word == "file":
                name, data = rest.split(" ", 1)
                case["files"].append(("file", name.strip("'"), eval(data, {"__builtins__": {}})))
            elif word == "sparse":
                name, size = rest.split(" ", 1)
                case["files"].append(("sparse", name.strip("'"), int(size)))
            elif word == "copy":
                name, src = rest.split(" ", 1)
                case["files"].append(("copy", name.strip("'"), src.strip()))
            elif word == "cmd":
                case["cmd"] = rest
            elif word == "expect":
                case["expect"].append(rest)
            else:
                sys.exit(f"{path}:{lineno}: unknown word '{word}'")
    return cases


def as_bytes(text):
    """A token with \\xNN escapes as the bytes it names (the rest as UTF-8)."""
    if "\\x" not in text:
        return text.encode("utf-8")
    out, i = bytearray(), 0
    while i < len(text):
        if text.startswith("\\x", i):
            out.append(int(text[i + 2 : i + 4], 16))
            i += 4
        else:
            out += text[i].encode("utf-8")
            i += 1
    return bytes(out)


def run_case(binary, case, scratch):
    tmp = os.path.join(scratch, case["name"])
    out = os.path.join(tmp, "out")
    os.makedirs(tmp)
    subst = {"{tmp}": tmp, "{out}": out, "{root}": ROOT}

    def fill(s):
        for k, v in subst.items():
            s = s.replace(k, v) if isinstance(s, str) else s.replace(k.encode(), v.encode())
        return s

    for kind, name, data in case["files"]:
        path = os.path.join(tmp.encode(), as_bytes(fill(name)))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if kind == "file":
            with open(path, "wb") as f:
                f.write(fill(data) if isinstance(data, bytes) else fill(data).encode("utf-8"))
        elif kind == "sparse":
            with open(path, "wb") as f:
                f.truncate(data)
        else:
            shutil.copyfile(os.path.join(ROOT, data), path)
    args = [as_bytes(fill(t)) for t in shlex.split(case["cmd"])]
    p = subprocess.run([binary.encode()] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT, timeout=120)
    err = p.stderr.decode("utf-8", "backslashreplace")
    problems = []
    if p.returncode != 2:
        problems.append(f"exit {p.returncode}, expected 2")
    if err.count("\n") != 1 or not err.endswith("\n"):
        problems.append(f"{err.count(chr(10))} lines on stderr, expected exactly one")
    if not err.startswith("orchard-bench: error: "):
        problems.append("stderr does not start with 'orchard-bench: error: '")
    for e in case["expect"]:
        if fill(e) not in err:
            problems.append(f"the line does not contain: {fill(e)}")
    if os.path.exists(out) and (not os.path.isdir(out) or os.listdir(out)):
        problems.append(f"the output folder {out} was written: {sorted(os.listdir(out))[:5]}")
    return problems, err, p.stdout.decode("utf-8", "backslashreplace")


def check(binary, case, scratch):
    """The problems of one case, each a line (empty: refused as promised)."""
    if case["cmd"] is None or not case["expect"]:
        return ["needs a cmd and an expect line"]
    problems, err, out = run_case(binary, case, scratch)
    if os.environ.get("OB_CATALOGUE_VERBOSE"):
        print(f"{case['name']}: {err.strip()}")
    if problems:
        problems.append(f"stderr: {err!r}")
        if out:
            problems.append(f"stdout: {out[:300]!r}")
    return problems


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    binary = os.path.abspath(sys.argv[1])
    only = sys.argv[3] if len(sys.argv) > 3 and sys.argv[2] == "-k" else None
    cases = parse(os.path.join(HERE, "cases.txt"))
    names = [c["name"] for c in cases]
    dupes = {n for n in names if names.count(n) > 1}
    if dupes:
        sys.exit(f"cases.txt: repeated case names: {sorted(dupes)}")
    selected = [c for c in cases if not only or only in c["name"]]
    failed = 0
    with tempfile.TemporaryDirectory(prefix="ob_bad_inputs_") as scratch:
        # Each case is one short process that fails at validation: run them side by side.
        with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
            results = list(pool.map(lambda c: check(binary, c, scratch), selected))
    for case, problems in zip(selected, results):
        if problems:
            failed += 1
            print(f"FAIL {case['name']} (cases.txt:{case['line']}): " + "\n     ".join(problems))
    ran = len(selected)
    print(f"bad inputs: {ran - failed} of {ran} cases refused as promised")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
