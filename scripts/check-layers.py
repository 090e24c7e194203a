#!/usr/bin/env python3
"""Checks the project's layering by reading its #include lines.

  check-layers.py [SOURCE_DIR]

- The core (Core/) is VTK-free: std and OpenMP only, and none of the layers
  above it.
- The VTK modules (Rendering/, Filters/) include nothing of the ParaView
  layer (Plugin/, vtkPV*, vtkSM*, ParaView's own headers).
- The VTK-facing classes (Rendering/, Filters/, Plugin/) depend on each
  other in no cycle: a class is its header and source together (with its
  private XInternals.h and XStatistics.cxx), so mapper.cxx including frame.h
  while frame.cxx includes mapper.h is a cycle.
- The core's headers include each other in no cycle (its public headers,
  slv/X.h, are interfaces that several sources implement).

Exits 1 with every violation listed, 0 when the tree is clean.
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]', re.M)
CODE = (".h", ".cxx", ".cpp", ".h.in", ".cxx.in")
LAYERS = {"Core": 0, "Rendering": 1, "Filters": 1, "Plugin": 2}
PARAVIEW = re.compile(r"^(vtkPV|vtkSM|vtkSI|pq|vtkScanlineVolumeRepresentation)")


def sources(root):
    for top in LAYERS:
        for base, dirs, files in os.walk(os.path.join(root, top)):
            dirs[:] = [d for d in dirs if d not in ("fuzz",)]
            for f in files:
                if f.endswith(CODE):
                    yield os.path.join(base, f)


def unit(path, layer):
    """What a file belongs to in the dependency graph: in the core the file
    itself, above it the class (its name without suffix and private parts)."""
    name = os.path.basename(path)
    if layer == "Core":
        return name
    for suffix in (".h.in", ".cxx.in", ".h", ".cxx", ".cpp"):
        if name.endswith(suffix):
            name = name[: -len(suffix)]
            break
    return re.sub(r"(Internals|Statistics)$", "", name)


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), ".."))
    files = list(sources(root))
    by_name = {}
    for f in files:
        by_name.setdefault(os.path.basename(f), []).append(f)
    problems = []
    graph = {}
    for f in files:
        rel = os.path.relpath(f, root)
        layer = rel.split(os.sep)[0]
        with open(f, encoding="utf-8", errors="replace") as fh:
            text = fh.read()
        for inc in INCLUDE.findall(text):
            base = os.path.basename(inc)
            if layer == "Core" and (base.startswith("vtk") or "slv/" not in inc and
                                    base in by_name and not by_name[base][0].startswith(
                                        os.path.join(root, "Core"))):
                problems.append("%s: the VTK-free core includes %s" % (rel, inc))
            if LAYERS[layer] == 1 and PARAVIEW.match(base):
                problems.append("%s: a VTK module includes the ParaView layer's %s" % (rel, inc))
            if base in by_name:
                targets = [t for t in by_name[base]]
                for t in targets:
                    tl = os.path.relpath(t, root).split(os.sep)[0]
                    if LAYERS[tl] > LAYERS[layer]:
                        problems.append("%s (%s) includes %s of the higher layer %s" %
                                        (rel, layer, inc, tl))
                if layer == "Core" and not f.endswith(".h"):
                    continue  # a core source includes headers only: no cycle through it
                tl = os.path.relpath(targets[0], root).split(os.sep)[0]
                if unit(base, tl) != unit(f, layer):
                    graph.setdefault(unit(f, layer), set()).add(unit(base, tl))
    # Cycles among the units (depth-first search, colours).
    state = {}
    stack = []

    def visit(u):
        state[u] = 1
        stack.append(u)
        for v in sorted(graph.get(u, ())):
            if state.get(v) == 1:
                problems.append("include cycle: " + " -> ".join(stack[stack.index(v):] + [v]))
            elif v not in state:
                visit(v)
        stack.pop()
        state[u] = 2

    for u in sorted(graph):
        if u not in state:
            visit(u)
    for p in problems:
        print(p)
    if problems:
        return 1
    print("check-layers: %d files, %d units, no violation" % (len(files), len(graph)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
