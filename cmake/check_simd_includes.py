#!/usr/bin/env python3
"""Every source that tests the SIMD macros (SOFTGFX_SIMD_AVX2 and friends) includes the header that
defines them (raster/detail/simd.h) itself: without it the preprocessor takes the undefined macro
as 0 and the file silently compiles its scalar fallback, with the same results and none of the
speed, so no other test notices.  Prints each offending file and exits 1 when there is one.

usage: check_simd_includes.py SRC_DIR   (the src/ folder holding softgfx/)"""
import pathlib
import re
import sys

MACRO = re.compile(r'^\s*#\s*(?:el)?if\b.*\bSOFTGFX_SIMD_\w+', re.MULTILINE)
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]softgfx/raster/detail/simd\.h[>"]', re.MULTILINE)
DEFINES = "raster/detail/simd.h"


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1])
    problems = []
    for path in sorted(root.rglob("*")):
        if path.suffix not in (".h", ".cpp") or path.as_posix().endswith(DEFINES):
            continue
        text = path.read_text(encoding="utf-8")
        if MACRO.search(text) and not INCLUDE.search(text):
            problems.append(f"{path}: tests a SOFTGFX_SIMD_ macro without including softgfx/{DEFINES}")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
