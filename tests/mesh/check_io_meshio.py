#!/usr/bin/python3
"""Reads back with meshio the files io_roundtrip_writer wrote, and compares them exactly
(coordinates bit for bit as float64) with its reference.json.

    /usr/bin/python3 check_io_meshio.py DIR

Run it with Debian's /usr/bin/python3 (python3-meshio): the python3 first on PATH may be another
interpreter. A missing meshio is a failure, not a skip.
"""
import json
import pathlib
import sys

import meshio
import numpy as np


def hexes(rows):
    return np.array([[float.fromhex(x) for x in row] for row in rows], dtype=np.float64)


def bits_equal(a, b):
    a = np.ascontiguousarray(a, dtype=np.float64)
    b = np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def differences(got, want):
    if got.shape != want.shape:
        return f"shape {got.shape}, want {want.shape}"
    rows = [i for i in range(len(want)) if not bits_equal(got[i], want[i])]
    return "; ".join(f"point {i}: {[float(x).hex() for x in got[i]]}, want "
                     f"{[float(x).hex() for x in want[i]]}" for i in rows)


def blocks(mesh, cell_type):
    """Indices of the cell blocks of a type (meshio splits Gmsh files per entity block)."""
    return [i for i, c in enumerate(mesh.cells) if c.type == cell_type]


def cells(mesh, cell_type):
    ids = blocks(mesh, cell_type)
    if not ids:
        return np.zeros((0, 0), dtype=int)
    return np.concatenate([mesh.cells[i].data for i in ids])


def cell_data(mesh, name, cell_type):
    if name not in mesh.cell_data:
        raise AssertionError(f"no cell data {name!r} (has {sorted(mesh.cell_data)})")
    return np.concatenate([np.asarray(mesh.cell_data[name][i]) for i in blocks(mesh, cell_type)])


def check(cond, what):
    if not cond:
        raise AssertionError(what)


def check_file(path, ref, volume, labels_key, shared_vertices=True, ordered=True):
    """`ordered`: the cells come in the reference order. Not for Gmsh files: tetfront writes one
    element block per label and keeps the order in the element tags, which meshio drops; there
    the (cell, label) pairs are compared as sets."""
    mesh = meshio.read(path)
    pts = ref["points"] if volume else ref["points"][:8]
    tris = ref["triangles"]
    if shared_vertices:
        check(bits_equal(mesh.points, pts), "points differ: " + differences(mesh.points, pts))
    else:  # STL: meshio merges corners itself; compare the corners' coordinates
        got = mesh.points[cells(mesh, "triangle")]
        check(bits_equal(got, pts[tris]), "triangle corners differ")
    kinds = [("triangle", tris, "labels", "boundary_label")]
    if volume:
        kinds.append(("tetra", ref["tets"], "regions", "region"))
    for cell_type, want_cells, ref_key, vtu_name in kinds:
        got_cells = cells(mesh, cell_type)
        name = vtu_name if labels_key == "vtu" else labels_key
        got_labels = None if name is None else cell_data(mesh, name, cell_type)
        want_labels = ref[ref_key]
        if not shared_vertices:
            continue  # corners compared above; STL has no labels
        if ordered:
            check(np.array_equal(got_cells, want_cells), f"{cell_type} cells differ")
            if got_labels is not None:
                check(np.array_equal(got_labels, want_labels), f"{name} of the {cell_type} cells differs")
        else:
            pairs = lambda c, l: sorted((tuple(int(x) for x in row), int(lab)) for row, lab in zip(c, l))
            check(len(got_cells) == len(want_cells), f"{len(got_cells)} {cell_type} cells, want {len(want_cells)}")
            check(pairs(got_cells, got_labels) == pairs(want_cells, want_labels),
                  f"{cell_type} cells or their {name} differ")
    if labels_key == "vtu":
        if volume:
            check(np.array_equal(cell_data(mesh, "boundary_label", "tetra"),
                                 np.full(len(ref["tets"]), -1)), "boundary_label of tets is not -1")
            check(np.array_equal(cell_data(mesh, "region", "triangle"),
                                 np.full(len(tris), -1)), "region of triangles is not -1")
            check(bits_equal(cell_data(mesh, "quality", "tetra"), ref["quality"]),
                  "quality differs")
            check(bits_equal(cell_data(mesh, "quality", "triangle"), np.zeros(len(tris))),
                  "quality of triangles is not 0")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: check_io_meshio.py DIR")
    d = pathlib.Path(sys.argv[1])
    raw = json.loads((d / "reference.json").read_text())
    ref = {
        "points": hexes(raw["points"]),
        "tets": np.array(raw["tets"], dtype=int),
        "regions": np.array(raw["regions"], dtype=int),
        "quality": np.array([float.fromhex(q) for q in raw["quality"]]),
        "triangles": np.array(raw["triangles"], dtype=int),
        "labels": np.array(raw["labels"], dtype=int),
    }
    cases = [  # file, volume, label array, shared vertices, cells in order
        ("cube.mesh", True, "medit:ref", True, True),
        ("cube.msh", True, "gmsh:physical", True, False),
        ("cube.vtu", True, "vtu", True, True),
        ("surface.off", False, None, True, True),
        ("surface.stl", False, None, False, True),
        ("surface.obj", False, None, True, True),
        ("surface.mesh", False, "medit:ref", True, True),
        ("surface.msh", False, "gmsh:physical", True, False),
        ("surface.vtu", False, "vtu", True, True),
    ]
    failed = 0
    for name, volume, labels, shared, ordered in cases:
        try:
            check_file(d / name, ref, volume, labels, shared, ordered)
            print(f"ok      {name}")
        except Exception as e:  # report every file, then fail
            failed += 1
            print(f"FAILED  {name}: {type(e).__name__}: {e}")
    print(f"meshio {meshio.__version__}: {len(cases) - failed} of {len(cases)} files read back exactly")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
