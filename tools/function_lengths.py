#!/usr/bin/env python3
"""Lists the functions longer than a limit (default 80 lines), longest first.

Issue 18 item 4 asks that no function outside generated tables grows past what one reader
holds (~80 lines); this measures it. Function extents come from universal-ctags
(`--fields=+ne` gives each definition's first and last line), so a function is measured from
its signature to its closing brace, comments and blank lines included.

Usage: tools/function_lengths.py [--limit N] [--all] [DIR ...]
  DIR defaults to src plotter python (relative to the repository root).
  --all lists every function, not only those over the limit.
"""
import argparse
import json
import pathlib
import re
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_DIRS = ["src", "plotter", "python"]
SOURCE_SUFFIXES = {".cpp", ".hpp", ".cc", ".h", ".py"}


def function_extents(paths):
    """Yields (length, name, file, first line) for every function definition ctags finds."""
    ctags = shutil.which("ctags")
    if ctags is None:
        sys.exit("function_lengths.py needs universal-ctags (apt-get install universal-ctags)")
    files = [str(p) for d in paths for p in sorted(d.rglob("*")) if p.suffix in SOURCE_SUFFIXES]
    if not files:
        return
    # C++ headers are parsed as C++, not C; kinds f (function) and m (Python method) only.
    command = [ctags, "--output-format=json", "--fields=+neKZ", "--langmap=C++:+.hpp.h",
               "--kinds-C++=f", "--kinds-Python=fm", "-f", "-", *files]
    output = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    for line in output.splitlines():
        tag = json.loads(line)
        if tag.get("_type") != "tag" or "end" not in tag:
            continue
        first, last = tag["line"], tag["end"]
        scope = tag.get("scope")
        name = f"{scope}::{tag['name']}" if scope else tag["name"]
        # ctags names anonymous namespaces and lambdas __anonXXXX; one readable word instead.
        name = re.sub(r"__anon[0-9a-f]+", "(anon)", name)
        path = pathlib.Path(tag["path"]).resolve().relative_to(ROOT)
        yield last - first + 1, name, str(path), first


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=80)
    parser.add_argument("--all", action="store_true")
    parser.add_argument("dirs", nargs="*", default=DEFAULT_DIRS)
    args = parser.parse_args()
    paths = [(ROOT / d) for d in args.dirs]
    rows = sorted(function_extents(paths), key=lambda row: (-row[0], row[2], row[3]))
    shown = rows if args.all else [row for row in rows if row[0] > args.limit]
    for length, name, path, first in shown:
        print(f"{length:5d}  {name}  {path}:{first}")
    if not args.all:
        print(f"{len(shown)} functions over {args.limit} lines", file=sys.stderr)


if __name__ == "__main__":
    main()
