#!/usr/bin/env python3
"""Checks the layout of solver/: no file over 350 lines, and no include cycle between
its folders (config, core, diagnostics, ...; files at the top of solver/ count as the
folder "."). Prints the folder graph; exits 1 on a violation.
    scripts/check_solver_layout.py [SOLVER_DIR]"""
import pathlib
import re
import sys

MAX_LINES = 350

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent / "solver")
include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
folders = {p.name for p in root.iterdir() if p.is_dir()}
edges = {}
problems = []
for f in sorted(root.rglob("*")):
    if f.suffix not in (".hpp", ".cpp"):
        continue
    text = f.read_text()
    lines = text.count("\n")
    if lines > MAX_LINES:
        problems.append(f"{f.relative_to(root)}: {lines} lines (over {MAX_LINES})")
    src = f.parent.relative_to(root).parts[0] if f.parent != root else "."
    for inc in include.findall(text):
        head = inc.split("/")[0]
        dst = head if "/" in inc and head in folders else "."
        if dst != src:
            edges.setdefault(src, set()).add(dst)

# a cycle between folders: depth-first search over the folder graph (the root "." may
# include every folder, but no folder may include the root)
for src, dsts in edges.items():
    if "." in dsts and src != ".":
        problems.append(f"solver/{src}/ includes a file at the top of solver/")
state = {}
def visit(node, path):
    state[node] = 1
    for nxt in sorted(edges.get(node, ())):
        if state.get(nxt) == 1:
            problems.append("include cycle: " + " -> ".join(path[path.index(nxt):] + [nxt]))
        elif nxt not in state:
            visit(nxt, path + [nxt])
    state[node] = 2
for node in sorted(edges):
    if node not in state:
        visit(node, [node])

for src in sorted(edges):
    print(f"{src:12s} -> {', '.join(sorted(edges[src]))}")
for p in problems:
    print("error:", p)
sys.exit(1 if problems else 0)
