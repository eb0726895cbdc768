#!/usr/bin/env python3
"""Checks that the commands shown in README.md and docs/ run from a checkout as printed.

A user copies a command from the docs into a shell at the repository's root, so each one must
name programs by their path in the build tree (not by a bare name that is on nobody's PATH), must
point at files that exist, and must not lean on folders outside the repository (/tmp drivers,
another engineer's build folder, a folder beside the checkout).

Usage: check_doc_commands.py SOURCE_DIR BUILD_DIR   (BUILD_DIR is the tree the docs call build/)
"""
import os
import re
import sys

OUTSIDE = re.compile(r"(?<![\w.])(/tmp/|/work/|~/|\.\./)")
BUILD_PATH = re.compile(r"(?<![\w/])(?:\./)?build/[\w./+-]+")
CODE_SPAN = re.compile(r"`([^`]+)`")


def documents(source_dir):
    yield os.path.join(source_dir, "README.md")
    for root, dirs, files in os.walk(os.path.join(source_dir, "docs")):
        dirs[:] = [d for d in dirs if d != "spec"]  # the spec is prose, not commands
        for name in sorted(files):
            if name.endswith(".md"):
                yield os.path.join(root, name)


def commands(path):
    """Yields (line number, text) of every fenced block line and inline code span (a span may
    wrap over lines of its paragraph)."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    prose = []  # (line number, text) outside fences
    fenced = False
    for number, line in enumerate(lines, 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
        elif fenced:
            yield number, line.strip()
        else:
            prose.append((number, line))
    text = "\n".join(line for _, line in prose)
    for match in CODE_SPAN.finditer(text):
        number = prose[text.count("\n", 0, match.start())][0]
        yield number, " ".join(match.group(1).split())


def executables(build_dir):
    names = set()
    for root, dirs, files in os.walk(build_dir):
        dirs[:] = [d for d in dirs if d != "CMakeFiles"]
        for name in files:
            full = os.path.join(root, name)
            if os.access(full, os.X_OK) and "." not in name:
                names.add(name)
    return names


def problems(source_dir, build_dir):
    programs = executables(build_dir) - {"ocpgen"}  # ocpgen is installed by `cmake --install`
    for doc in documents(source_dir):
        shown = os.path.relpath(doc, source_dir)
        for number, text in commands(doc):
            where = f"{shown}:{number}"
            if OUTSIDE.search(text):
                yield f"{where}: points outside the repository: {text}"
            words = text.split()
            if len(words) > 1 and words[0] in programs:  # a program run with arguments
                yield f"{where}: '{words[0]}' is not on PATH; name it by its path under build/: {text}"
            for path in BUILD_PATH.findall(text):
                relative = path[2:] if path.startswith("./") else path
                if not os.path.exists(os.path.join(build_dir, relative[len("build/"):])):
                    yield f"{where}: {path} is not in the build tree: {text}"


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    found = list(problems(sys.argv[1], sys.argv[2]))
    for line in found:
        print(line)
    print(f"{len(found)} command(s) that do not run from a checkout as shown")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
