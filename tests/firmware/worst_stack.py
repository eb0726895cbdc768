#!/usr/bin/env python3
"""Worst-case stack of a firmware image from GCC's -fcallgraph-info=su files (.ci).

Each .ci file holds one node per function with its static frame ("N bytes (static)") and one edge
per call site. The worst case from the entry (main) is the largest sum of frames along a call
path. Two figures are printed: over every call main can make, and over the default RTI path
(preparation, feedback, shift at default options), which leaves out the nodes whose names match
--exclude (the optional curvature safeguard and sqp(), both off by default). A dynamic frame
(alloca, variable-length array) or recursion fails the check, since then no bound follows from
the graph. An indirect call counts --indirect-budget bytes (the image has two kinds: the static
constructors that reset_handler runs before main, and the user clock RtiOptions::clock, null in
the image; a user's clock must fit that budget). Library functions without a .ci (memcpy, sqrt)
count 0 and are listed.

usage: worst_stack.py [--limit BYTES] [--entry reset_handler] [--exclude REGEX]
                      [--indirect-budget BYTES] DIR_WITH_CI_FILES...

The folders (searched recursively) hold one image's objects: its own and its libraries'.
"""
import argparse
import pathlib
import re
import subprocess
import sys

DEFAULT_EXCLUDE = r"curvature|semidefinite|::sqp|merit"


def strip(title):
    return title.split(":", 1)[1] if ":" in title and not title.startswith("_Z") else title


def read_graph(folders):
    frames, labels, calls, dynamic = {}, {}, {}, []
    node = re.compile(r'^node: \{ title: "([^"]*)" label: "([^"]*)"')
    edge = re.compile(r'^edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
    for ci in sorted(ci for folder in folders for ci in pathlib.Path(folder).rglob("*.ci")):
        for line in ci.read_text().splitlines():
            if m := node.match(line):
                name, label = strip(m.group(1)), m.group(2)
                labels.setdefault(name, label.split("\\n")[0])
                if s := re.search(r"\\n(\d+) bytes \(([a-z,]+)\)", label):
                    frames[name] = int(s.group(1))
                    if s.group(2) != "static":
                        dynamic.append(name)
            elif m := edge.match(line):
                calls.setdefault(strip(m.group(1)), set()).add(strip(m.group(2)))
    return frames, labels, calls, dynamic


def worst_path(entry, frames, labels, calls, exclude, indirect_budget):
    memo, on_path, problems = {}, set(), []

    def visit(f):
        if f in memo:
            return memo[f]
        if f in on_path:
            problems.append(f"recursion through {labels.get(f, f)[:120]}")
            return 0, [f]
        if f == "__indirect_call":
            return indirect_budget, [f]
        on_path.add(f)
        best, best_path = 0, []
        for g in sorted(calls.get(f, ())):
            if exclude and exclude.search(labels.get(g, g)):
                continue
            depth, path = visit(g)
            if depth > best:
                best, best_path = depth, path
        on_path.discard(f)
        memo[f] = (frames.get(f, 0) + best, [f] + best_path)
        return memo[f]

    depth, path = visit(entry)
    return depth, path, problems


def report(title, depth, path, frames, labels):
    print(f"{title}: {depth} bytes")
    names = subprocess.run(["c++filt"], input="\n".join(path), capture_output=True, text=True)
    for f, shown in zip(path, names.stdout.splitlines()):
        print(f"  {frames.get(f, 0):6d}  {labels.get(f, shown)[:150]}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--limit", type=int, default=0, help="fail if the default path exceeds this")
    ap.add_argument("--entry", default="reset_handler")
    ap.add_argument("--indirect-budget", type=int, default=0)
    ap.add_argument("--exclude", default=DEFAULT_EXCLUDE)
    ap.add_argument("folders", nargs="+")
    a = ap.parse_args()
    frames, labels, calls, dynamic = read_graph(a.folders)
    if a.entry not in frames:
        print(f"no frame for {a.entry} in {' '.join(a.folders)}")
        return 1
    all_depth, all_path, _ = worst_path(a.entry, frames, labels, calls, None, a.indirect_budget)
    report("worst case over every call from " + a.entry, all_depth, all_path, frames, labels)
    depth, path, problems = worst_path(a.entry, frames, labels, calls, re.compile(a.exclude),
                                       a.indirect_budget)
    report(f"worst case on the default path (without /{a.exclude}/)", depth, path, frames, labels)
    unknown = sorted({g for f in calls for g in calls[f] if g not in frames} - {"__indirect_call"})
    print("without a frame (library code, counted 0):", ", ".join(labels.get(g, g) for g in unknown))
    indirect = sorted({labels.get(f, f).split("(")[0] for f in calls if "__indirect_call" in calls[f]})
    print(f"indirect calls (counted {a.indirect_budget} bytes) from:", ", ".join(indirect))
    problems += [f"dynamic frame in {labels.get(f, f)[:120]}" for f in dynamic]
    for p in problems:
        print("cannot bound the stack:", p)
    if problems or (a.limit and depth > a.limit):
        print(f"FAIL: limit {a.limit} bytes")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
