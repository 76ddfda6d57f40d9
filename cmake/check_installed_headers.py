#!/usr/bin/env python3
"""The installed headers are the public API and stand on their own: installs the build tree into
a scratch prefix, then fails when a detail/ header was installed or when an installed header
includes a softgfx header that was not installed (a detail/ header, a test helper), naming the
file and line.

usage: check_installed_headers.py CMAKE BUILD_DIR"""
import pathlib
import re
import subprocess
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](softgfx/[^>"]+)[>"]')


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    cmake, build = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as prefix:
        run = subprocess.run([cmake, "--install", build, "--prefix", prefix], capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stdout + run.stderr)
            return 1
        include = pathlib.Path(prefix) / "include"
        headers = sorted((include / "softgfx").rglob("*.h"))
        if not headers:
            print(f"no headers installed under {include}/softgfx")
            return 1
        problems = []
        for path in headers:
            rel = path.relative_to(include)
            if "detail" in rel.parts:
                problems.append(f"{rel}: a detail/ header is installed (the install rule must exclude detail/)")
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(line)
                if m and not (include / m.group(1)).is_file():
                    problems.append(f"src/{rel}:{number}: the installed header includes <{m.group(1)}>, "
                                    "which is not installed (internal headers live in detail/ and only "
                                    ".cpp files and tests include them)")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
