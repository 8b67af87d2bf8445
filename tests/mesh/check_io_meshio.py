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


def check_file(path, ref, volume, labels_key, shared_vertices=True):
    mesh = meshio.read(path)
    pts = ref["points"] if volume else ref["points"][:8]
    tris = ref["triangles"]
    if shared_vertices:
        check(bits_equal(mesh.points, pts), "points differ: " + differences(mesh.points, pts))
        check(np.array_equal(cells(mesh, "triangle"), tris), "triangles differ")
    else:  # STL: meshio merges corners itself; compare the corners' coordinates
        got = mesh.points[cells(mesh, "triangle")]
        check(bits_equal(got, pts[tris]), "triangle corners differ")
    if volume:
        check(np.array_equal(cells(mesh, "tetra"), ref["tets"]), "tetrahedra differ")
    if labels_key is None:
        return
    if labels_key == "vtu":
        check(np.array_equal(cell_data(mesh, "boundary_label", "triangle"), ref["labels"]),
              "boundary_label of the triangles differs")
        if volume:
            check(np.array_equal(cell_data(mesh, "boundary_label", "tetra"),
                                 np.full(len(ref["tets"]), -1)), "boundary_label of tets is not -1")
            check(np.array_equal(cell_data(mesh, "region", "tetra"), ref["regions"]),
                  "region of the tets differs")
            check(np.array_equal(cell_data(mesh, "region", "triangle"),
                                 np.full(len(tris), -1)), "region of triangles is not -1")
            check(bits_equal(cell_data(mesh, "quality", "tetra"), ref["quality"]),
                  "quality differs")
            check(bits_equal(cell_data(mesh, "quality", "triangle"), np.zeros(len(tris))),
                  "quality of triangles is not 0")
        return
    check(np.array_equal(cell_data(mesh, labels_key, "triangle"), ref["labels"]),
          f"{labels_key} of the triangles differs")
    if volume:
        check(np.array_equal(cell_data(mesh, labels_key, "tetra"), ref["regions"]),
              f"{labels_key} of the tetrahedra differs")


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
    cases = [
        ("cube.mesh", True, "medit:ref", True),
        ("cube.msh", True, "gmsh:physical", True),
        ("cube.vtu", True, "vtu", True),
        ("surface.off", False, None, True),
        ("surface.stl", False, None, False),
        ("surface.obj", False, None, True),
        ("surface.mesh", False, "medit:ref", True),
        ("surface.msh", False, "gmsh:physical", True),
        ("surface.vtu", False, "vtu", True),
    ]
    failed = 0
    for name, volume, labels, shared in cases:
        try:
            check_file(d / name, ref, volume, labels, shared)
            print(f"ok      {name}")
        except Exception as e:  # report every file, then fail
            failed += 1
            print(f"FAILED  {name}: {type(e).__name__}: {e}")
    print(f"meshio {meshio.__version__}: {len(cases) - failed} of {len(cases)} files read back exactly")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
