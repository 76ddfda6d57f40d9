#!/usr/bin/env python3
"""Include layering of the library: the folders of src/softgfx/ form the pipeline, in this order,
and a folder includes only the folders before it (util/ everywhere).  A test (*_test.cpp) may also
include its own folder's headers, as any file may.  Prints every include that runs backwards as
file:line and exits 1 when there is one.

usage: check_layers.py SRC_DIR   (the src/ folder holding softgfx/)"""
import pathlib
import re
import sys

ORDER = ["math", "color", "image", "raster2d", "geometry", "scene", "shading", "raster",
         "visibility", "render", "trace", "radiosity", "pipeline", "distribute"]
ANYWHERE = {"util"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]softgfx/([^/>"]+)/')


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1]) / "softgfx"
    rank = {name: i for i, name in enumerate(ORDER)}
    problems = []
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        own = folder.name
        if own not in rank and own not in ANYWHERE:
            problems.append(f"{folder}: folder '{own}' has no place in the layer order (cmake/check_layers.py)")
            continue
        for path in sorted(folder.rglob("*")):
            if path.suffix not in (".h", ".cpp"):
                continue
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(1)
                if target == own or target in ANYWHERE:
                    continue
                if own in ANYWHERE:
                    problems.append(f"{path}:{number}: util/ includes softgfx/{target}/ (util may include only util)")
                elif target not in rank:
                    problems.append(f"{path}:{number}: includes unknown folder softgfx/{target}/")
                elif rank[target] > rank[own]:
                    problems.append(f"{path}:{number}: {own}/ includes softgfx/{target}/, which comes after it "
                                    f"in the pipeline order ({', '.join(ORDER)})")
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) against the layer order", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
