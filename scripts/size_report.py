#!/usr/bin/env python3
"""Counts what issue 28 calls small rooms: library files over 600 lines and functions over 80.

usage: scripts/size_report.py [--list] [--file-limit N] [--function-limit N] [FOLDER...]

The folders default to the libraries (engine association graph pipeline service sim report
python) and the tool
(cli). A function is a brace block opened on (or after) a line holding its parameter list,
outside any other function: its length runs from the first line of its signature to its
closing brace. Comments and string literals are stripped before braces are counted. Prints a
line per folder and the totals; --list names every file and function over the limits.
"""
import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT = ["engine", "association", "graph", "pipeline", "service", "sim", "report", "python", "cli"]
NOT_FUNCTIONS = re.compile(
    r"^\s*(namespace|class|struct|enum|union|extern|if|for|while|switch|do|else|try|catch)\b")


def strip(text):
    """The text with comments, string and character literals blanked, lines kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + (m.group(1) if m else "") + '"', i)
            j = n if end < 0 else end + len(m.group(1) if m else "") + 2
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name line, length) of every outermost function body of the file."""
    lines = strip(path.read_text(errors="replace")).split("\n")
    found, depth, in_function, start, sig_start = [], 0, None, 0, None
    for number, line in enumerate(lines, 1):
        code = line.strip()
        if in_function is None and sig_start is None and "(" in code and not NOT_FUNCTIONS.match(code):
            if not code.startswith("#") and not code.endswith(";"):
                sig_start = number
        for ch in line:
            if ch == "{":
                if in_function is None and sig_start is not None:
                    in_function, start = depth, sig_start
                depth += 1
            elif ch == "}":
                depth -= 1
                if in_function is not None and depth == in_function:
                    found.append((lines[start - 1].strip()[:70], start, number - start + 1))
                    in_function = None
                    sig_start = None
        if in_function is None and sig_start is not None and (code.endswith(";") or code == ""):
            sig_start = None  # a declaration or a call, not a definition
        if in_function is None and sig_start is not None and number - sig_start > 8:
            sig_start = None
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("folders", nargs="*", default=DEFAULT)
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--file-limit", type=int, default=600)
    ap.add_argument("--function-limit", type=int, default=80)
    a = ap.parse_args()
    total_files = total_functions = 0
    for folder in a.folders:
        files = sorted(p for ext in ("*.cpp", "*.hpp") for p in (ROOT / folder).rglob(ext))
        big_files, big_functions = [], []
        for p in files:
            n = p.read_text(errors="replace").count("\n")
            if n > a.file_limit:
                big_files.append((p, n))
            for name, line, length in functions(p):
                if length > a.function_limit:
                    big_functions.append((p, line, length, name))
        total_files += len(big_files)
        total_functions += len(big_functions)
        print(f"{folder}: {len(big_files)} files over {a.file_limit} lines, "
              f"{len(big_functions)} functions over {a.function_limit}")
        if a.list:
            for p, n in big_files:
                print(f"  file {p.relative_to(ROOT)}: {n} lines")
            for p, line, length, name in sorted(big_functions, key=lambda x: -x[2]):
                print(f"  function {p.relative_to(ROOT)}:{line}: {length} lines  {name}")
    print(f"total: {total_files} files over {a.file_limit} lines, "
          f"{total_functions} functions over {a.function_limit}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
