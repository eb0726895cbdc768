#!/usr/bin/env python3
"""Fails if a firmware image links heap, exception or RTTI support.

Forbidden: malloc, free, realloc, calloc and their reentrant forms, operator new / delete,
__cxa_* (exception throwing, guards of function-local statics, pure-virtual handlers), _Unwind_*
and typeinfo (_ZTI*, _ZTS*). For each symbol found, the functions of the project's own objects
that reference it are listed (from their relocation sections: -ffunction-sections gives one per
function), so the failure says which code pulls it in.

usage: image_symbols.py --nm NM --readelf READELF --objects DIR IMAGE
"""
import argparse
import pathlib
import re
import subprocess
import sys

FORBIDDEN = re.compile(
    r"^(_?malloc|_?free|_?realloc|_?calloc|_malloc_r|_free_r|_realloc_r|_calloc_r|_sbrk_r"
    r"|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_.*|_Unwind_.*|__gxx_personality.*|_ZTI.*|_ZTS.*)$")


def defined_symbols(nm, image):
    out = subprocess.run([nm, "--defined-only", image], check=True, capture_output=True, text=True)
    return sorted({line.split()[-1] for line in out.stdout.splitlines() if len(line.split()) == 3})


def referencing_functions(readelf, objects, symbol):
    """Functions (demangled section names) of the objects whose relocations name `symbol`."""
    found = set()
    for obj in sorted(pathlib.Path(objects).glob("*.obj")):
        out = subprocess.run([readelf, "-rW", str(obj)], check=True, capture_output=True, text=True)
        section = None
        for line in out.stdout.splitlines():
            m = re.match(r"Relocation section '\.rel\.text\.(\S+)'", line)
            if m:
                section = m.group(1)
            elif section and line.split() and line.split()[-1] == symbol:
                found.add(section)
    if not found:
        return []
    out = subprocess.run(["c++filt"], input="\n".join(sorted(found)), capture_output=True, text=True)
    return out.stdout.splitlines()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nm", required=True)
    ap.add_argument("--readelf", required=True)
    ap.add_argument("--objects", required=True)
    ap.add_argument("image")
    a = ap.parse_args()
    bad = [s for s in defined_symbols(a.nm, a.image) if FORBIDDEN.match(s)]
    if not bad:
        print(f"{a.image}: no heap, exception or RTTI support linked")
        return 0
    print(f"{a.image} links forbidden symbols:")
    for s in bad:
        print(f"  {s}")
        for f in referencing_functions(a.readelf, a.objects, s):
            print(f"      referenced by {f[:300]}")
    return 1


if __name__ == "__main__":
    sys.exit(main())
