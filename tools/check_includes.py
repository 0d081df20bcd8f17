#!/usr/bin/env python3
"""Checks the include graph of the source folders (docs/architecture.md).

1. Layers: a file includes only its own layer or the ones below it, in the
   order spectral/, core/scene/, core/render/, core/output/, integrators/,
   tools/ (core/math.h serves every core layer and everything above).
2. Folders: no folder includes another in a circle, inside a layer too
   (core/render/ and core/render/materials/, integrators/path/ and reuse/).

Prints each violation with the file and line and exits 1; exits 0 when the
graph is clean. Usage: tools/check_includes.py [SOURCE_ROOT]
"""
import collections
import os
import re
import sys

LAYERS = ["spectral", "core/scene", "core/render", "core/output", "integrators", "tools"]
INCLUDE = re.compile(r'\s*#\s*include\s+"([^"]+)"')


def layer_of(folder):
    if folder == "core":  # core/math.h: below every core layer
        return -1
    for i, name in reversed(list(enumerate(LAYERS))):
        if folder == name or folder.startswith(name + "/"):
            return i
    return None


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    os.chdir(root)
    problems = []
    edges = collections.defaultdict(dict)  # folder -> {included folder: "file:line"}
    for top in ["spectral", "core", "integrators", "tools"]:
        for folder, _, files in os.walk(top):
            for name in sorted(files):
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.join(folder, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = os.path.dirname(m.group(1)) if "/" in m.group(1) else folder
                        if not os.path.isdir(target):
                            continue  # a third-party header ("CLI/CLI.hpp"), not ours
                        where = f"{path}:{number}"
                        mine, theirs = layer_of(folder), layer_of(target)
                        if mine is not None and theirs is not None and theirs > mine:
                            problems.append(f"{where}: {folder}/ includes {m.group(1)}, a layer above it")
                        if target != folder:
                            edges[folder].setdefault(target, where)

    # A circle between folders: a path back from an included folder.
    def reaches(start, goal):
        seen, stack = set(), [start]
        while stack:
            node = stack.pop()
            if node == goal:
                return True
            if node not in seen:
                seen.add(node)
                stack.extend(edges[node])
        return False

    for folder in sorted(edges):
        for target, where in sorted(edges[folder].items()):
            if folder < target and reaches(target, folder):
                back = edges[target].get(folder, "through other folders")
                problems.append(f"{where}: {folder}/ and {target}/ include each other (back: {back})")
    for p in problems:
        print(p)
    print(f"check_includes: {len(problems)} problem(s) in {sum(len(v) for v in edges.values())} folder links")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
