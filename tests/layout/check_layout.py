#!/usr/bin/env python3
"""The project's size limits, checked on the source tree: no function longer than 60 lines (its
definition, from signature to closing brace, as universal-ctags measures it) and no runtime header
longer than 400 lines. The generated solver is exempt: its model functions are straight-line code
by design.

Usage: check_layout.py SOURCE_DIR CTAGS
"""
import json
import pathlib
import subprocess
import sys

FUNCTION_LINES = 60
RUNTIME_FILE_LINES = 400
FOLDERS = ["apps", "bench", "examples", "firmware", "generator", "reference", "runtime", "sim", "tests"]


def long_functions(root, ctags):
    folders = [f for f in FOLDERS if (root / f).is_dir()]
    out = subprocess.run([ctags, "--output-format=json", "--fields=+ne", "--kinds-C++=f", "--kinds-C=f",
                          "--languages=C,C++", "-R", "-f", "-"] + folders,
                         cwd=root, check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        tag = json.loads(line)
        if tag.get("_type") != "tag" or "end" not in tag:
            continue
        length = tag["end"] - tag["line"] + 1
        if length > FUNCTION_LINES:
            yield f"{tag['path']}:{tag['line']}: function '{tag['name']}' has {length} lines (limit {FUNCTION_LINES})"


def long_runtime_files(root):
    for path in sorted((root / "runtime").rglob("*.hpp")):
        lines = len(path.read_text().splitlines())
        if lines > RUNTIME_FILE_LINES:
            yield f"{path.relative_to(root)}: {lines} lines (limit {RUNTIME_FILE_LINES} for a runtime file)"


def main():
    root, ctags = pathlib.Path(sys.argv[1]), sys.argv[2]
    problems = list(long_functions(root, ctags)) + list(long_runtime_files(root))
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} over the limits: split them (docs/architecture.md)")
        return 1
    print("every function and runtime file within the limits")
    return 0


if __name__ == "__main__":
    sys.exit(main())
