#!/usr/bin/env python3
"""Holds issue 21's size rules: no file in lib/ or capi/ over 450 lines, and no function in lib/
over 80 lines (signature to closing brace) except data tables (a body whose lines are mostly
rows: lines that open with '{' or a string). A definition is read from a line at column 0 that
ends in '{' to the next '}' at column 0, as the project's code is laid out. Prints the largest of each and fails on a breach."""
import pathlib
import re
import sys
import tempfile

MAX_FILE, MAX_FUNCTION = 450, 80

def sources(root, *folders):
    for folder in folders:
        for p in sorted((root / folder).rglob("*")):
            if p.suffix in (".cpp", ".h", ".hpp", ".c"):
                yield p

NOT_FUNCTION = re.compile(r"^(namespace|struct|class|enum|union|extern|typedef|template\s*<[^>]*>\s*(struct|class))\b|=\s*\{$")

def functions(lines):
    """(first line, last line) of each definition that opens at column 0 and closes at column 0."""
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.rstrip().endswith("{") and line[:1] not in (" ", "\t", "#", "/", "}", "") and not NOT_FUNCTION.search(line.strip()):
            # the signature may start on earlier lines (return type, template)
            start = i
            while start > 0 and lines[start - 1][:1] not in (" ", "\t", "", "/", "#", "}") and not lines[start - 1].rstrip().endswith((";", "{", "}")):
                start -= 1
            j = i + 1
            while j < len(lines) and not lines[j].startswith("}"):
                j += 1
            yield start, j
            i = j
        i += 1

def is_table(body):
    rows = [l.strip() for l in body if l.strip()]
    data = [l for l in rows if l.startswith(("{", '"')) or l.startswith("X(")]
    return rows and len(data) * 2 > len(rows)

def check(root, report=True):
    """The breaches of the rules in the tree at root; prints the largest of each when report."""
    failures = []
    largest_file = (0, "")
    largest_function = (0, "")
    for p in sources(root, "lib", "capi"):
        lines = p.read_text(encoding="utf-8", errors="replace").split("\n")
        n = len(lines) - (1 if lines and lines[-1] == "" else 0)
        rel = p.relative_to(root)
        largest_file = max(largest_file, (n, str(rel)))
        if n > MAX_FILE:
            failures.append(f"{rel}: {n} lines (at most {MAX_FILE})")
        if rel.parts[0] != "lib":
            continue
        for a, b in functions(lines):
            length = b - a + 1
            if is_table(lines[a + 1:b]):
                continue
            where = f"{rel}:{a + 1} {lines[a].strip()[:60]}"
            largest_function = max(largest_function, (length, where))
            if length > MAX_FUNCTION:
                failures.append(f"{where}: {length} lines (at most {MAX_FUNCTION})")
    if report:
        print(f"largest file in lib/ and capi/: {largest_file[1]}, {largest_file[0]} lines (limit {MAX_FILE})")
        print(f"longest function in lib/: {largest_function[1]}, {largest_function[0]} lines (limit {MAX_FUNCTION})")
    return failures


def self_test():
    """The check finds a file one line too long and a function one line too long, and passes a
    data table and a function at the limit."""
    with tempfile.TemporaryDirectory() as d:
        base = pathlib.Path(d)
        (base / "lib" / "x").mkdir(parents=True)
        (base / "capi").mkdir()
        (base / "capi" / "long.cpp").write_text("int a;\n" * (MAX_FILE + 1))
        long_fn = "void f() {\n" + "  g();\n" * (MAX_FUNCTION - 1) + "}\n"
        ok_fn = "void h() {\n" + "  g();\n" * (MAX_FUNCTION - 2) + "}\n"
        table = "const T& t() {\n  static const T rows[] = {\n" + '      {"a", 1},\n' * 200 + "  };\n  return rows;\n}\n"
        (base / "lib" / "x" / "f.cpp").write_text(long_fn + ok_fn + table)
        found = check(base, report=False)
        want = ["capi/long.cpp: 451 lines", "lib/x/f.cpp:1 void f() {: 81 lines"]
        if len(found) != 2 or not all(any(w in f for f in found) for w in want):
            print("self-test failed: found", found)
            sys.exit(1)


if __name__ == "__main__":
    self_test()
    failures = check(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "."))
    if failures:
        print("\n".join(failures))
        sys.exit(1)
