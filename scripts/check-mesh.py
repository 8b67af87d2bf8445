#!/usr/bin/python3
"""An independent sanity check of a tet mesh written by `tetfront mesh`, with meshio and numpy
only (no tetfront code): a second opinion on the certificate, in floating point.

    /usr/bin/python3 scripts/check-mesh.py MESH SURFACE

MESH is the .vtu or .mesh that tetfront wrote, SURFACE the surface it was made from. Checked:
  - every tet has positive volume: det[b-a, c-a, d-a] in float64, with Shewchuk's error bound
    for orient3d; a tet whose sign the bound cannot decide is counted as "undecided", not failed;
  - every face is shared by at most two tets;
  - the boundary faces (faces of exactly one tet) are the surface's triangles, matched by
    coordinates (bit for bit), and each is oriented as in the surface (its tet lies behind it);
    a polygon of an OFF surface (more than 3 vertices) is matched by the boundary faces on its
    vertices alone: n - 2 of them, each facing the way the polygon does, their area vectors
    adding up to the polygon's (Newell's), so that they tile it however it was cut;
  - the tets' volumes add up to the volume the surface encloses (relative 1e-9).
Prints "q_min VALUE" (the minimum of the mesh's "quality" cell data over tets, or "-" if the file
has none) and then one verdict line starting with "ok", "FAIL" or "PARTIAL" (the surface could not
be read, so the boundary was not compared). Exit status 0 for ok, 1 for FAIL, 2 for a usage error
or an unreadable mesh, 3 for PARTIAL.

Run it with Debian's /usr/bin/python3 (python3-meshio, python3-numpy): the python3 first on PATH
may be another interpreter. meshio cannot read every surface file tetfront can (COFF, OFF with
comments, PLY with extra elements), so OFF and ASCII PLY are read here by small readers of its
own.
"""
import os
import sys
import warnings

import numpy as np

try:
    import meshio
except ImportError:  # corpus-test checks for meshio first; this is for a direct call
    print("check-mesh.py: error: python3-meshio is not installed", file=sys.stderr)
    sys.exit(2)

# Shewchuk's o3derrboundA: |det - exact| <= EPS_BOUND * permanent.
EPS = np.finfo(np.float64).eps / 2
O3D_ERRBOUND = (7.0 + 56.0 * EPS) * EPS


class ReadError(Exception):
    pass


def read_off(path):
    """ASCII OFF with optional [ST][C][N]OFF header, '#' comments and trailing per-line data."""
    with open(path, "r", encoding="latin-1") as f:
        tokens_by_line = [ln.split("#", 1)[0].split() for ln in f]
    lines = [t for t in tokens_by_line if t]
    if not lines:
        raise ReadError("empty OFF file")
    head = lines[0]
    i = 0
    if head[0].endswith("OFF"):
        if head[0] not in ("OFF", "COFF", "NOFF", "CNOFF", "STOFF", "STCOFF", "STNOFF", "STCNOFF"):
            raise ReadError(f"OFF header {head[0]!r} not handled by this checker")
        head = head[1:]
        i = 1
        if not head:
            head = lines[1]
            i = 2
    else:
        i = 1
    nv, nf = int(head[0]), int(head[1])
    pts = np.array([[float(x) for x in ln[:3]] for ln in lines[i:i + nv]], dtype=np.float64)
    faces = lines[i + nv:i + nv + nf]
    if len(pts) != nv or len(faces) != nf:
        raise ReadError("truncated OFF file")
    polys = []
    for k, ln in enumerate(faces):
        n = int(ln[0])
        if n < 3 or len(ln) < n + 1:
            raise ReadError(f"OFF face {k} has {n} vertices, or fewer indices than it says")
        polys.append([int(x) for x in ln[1:n + 1]])
    return pts, polys


def read_ply_ascii(path):
    """ASCII PLY: the vertex element's x, y, z and the face element's first list property; any
    other element (edges, say, which meshio refuses) is skipped."""
    with open(path, "r", encoding="latin-1") as f:
        lines = f.read().split("\n")
    if not lines or lines[0].strip() != "ply":
        raise ReadError("not a PLY file")
    elements, i = [], 1
    while i < len(lines) and lines[i].strip() != "end_header":
        t = lines[i].split()
        if t and t[0] == "format" and t[1:2] != ["ascii"]:
            raise ReadError(f"PLY format {t[1:2]} not handled by this checker")
        if t and t[0] == "element":
            elements.append((t[1], int(t[2]), []))
        elif t and t[0] == "property" and elements:
            elements[-1][2].append(("list", t[-1]) if t[1] == "list" else ("scalar", t[-1]))
        i += 1
    body = [ln.split() for ln in lines[i + 1:] if ln.strip()]
    pts, faces, row = [], [], 0
    for name, count, props in elements:
        if row + count > len(body):
            raise ReadError(f"truncated PLY file (element {name})")
        for ln in body[row:row + count]:
            values, k = {}, 0
            for kind, prop in props:
                if kind == "list":
                    n = int(ln[k])
                    values[prop] = [int(x) for x in ln[k + 1:k + 1 + n]]
                    k += 1 + n
                else:
                    values[prop] = ln[k]
                    k += 1
            if name == "vertex":
                pts.append([float(values[c]) for c in ("x", "y", "z")])
            elif name == "face":
                faces.append(next(v for (kind, _), v in zip(props, values.values()) if kind == "list"))
        row += count
    if not faces:
        raise ReadError("no faces in the PLY file")
    return np.array(pts, dtype=np.float64).reshape(-1, 3), faces


def read_surface(path):
    """Points and faces (lists of vertex indices: triangles, or OFF's polygons)."""
    if path.lower().endswith(".off"):
        return read_off(path)
    if path.lower().endswith(".ply"):
        with open(path, "rb") as f:
            if b"format ascii" in f.read(200):
                return read_ply_ascii(path)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            m = meshio.read(path)
    except BaseException as e:  # meshio calls sys.exit() on some malformed files
        raise ReadError(f"meshio cannot read it: {type(e).__name__} {e}".strip()) from None
    tris = [c.data for c in m.cells if c.type == "triangle"]
    if not tris:
        raise ReadError("meshio found no triangles in it")
    return (np.asarray(m.points, dtype=np.float64)[:, :3],
            [list(t) for t in np.concatenate(tris).astype(np.int64)])


def read_tets(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = meshio.read(path)
    pts = np.asarray(m.points, dtype=np.float64)[:, :3]
    tets, q = [], []
    for k, c in enumerate(m.cells):
        if c.type != "tetra":
            continue
        tets.append(c.data)
        if "quality" in m.cell_data:
            q.append(np.asarray(m.cell_data["quality"][k], dtype=np.float64))
    if not tets:
        raise ReadError("no tetrahedra in the mesh")
    q_min = float(np.concatenate(q).min()) if q else None
    return pts, np.concatenate(tets).astype(np.int64), q_min


def orient(a, b, c, d):
    """det[a-d, b-d, c-d] per row, and its error bound. Positive when d lies behind the triangle
    a, b, c seen counter-clockwise; orient(b, c, d, a) = det[b-a, c-a, d-a] = 6 volume(abcd)."""
    ad, bd, cd = a - d, b - d, c - d
    m1 = bd[:, 1] * cd[:, 2] - bd[:, 2] * cd[:, 1]
    m2 = bd[:, 2] * cd[:, 0] - bd[:, 0] * cd[:, 2]
    m3 = bd[:, 0] * cd[:, 1] - bd[:, 1] * cd[:, 0]
    det = ad[:, 0] * m1 + ad[:, 1] * m2 + ad[:, 2] * m3
    perm = (np.abs(ad[:, 0]) * (np.abs(bd[:, 1] * cd[:, 2]) + np.abs(bd[:, 2] * cd[:, 1]))
            + np.abs(ad[:, 1]) * (np.abs(bd[:, 2] * cd[:, 0]) + np.abs(bd[:, 0] * cd[:, 2]))
            + np.abs(ad[:, 2]) * (np.abs(bd[:, 0] * cd[:, 1]) + np.abs(bd[:, 1] * cd[:, 0])))
    return det, O3D_ERRBOUND * perm


def check(mesh_path, surface_path):
    problems, notes = [], []
    try:
        pts, tets, q_min = read_tets(mesh_path)
    except Exception as e:
        print("q_min -")
        print(f"FAIL cannot read the mesh {mesh_path}: {e}")
        return 2
    print("q_min", "-" if q_min is None else repr(q_min))
    if tets.min() < 0 or tets.max() >= len(pts):
        print("FAIL a tet refers to a vertex that does not exist")
        return 1
    a, b, c, d = (pts[tets[:, k]] for k in range(4))

    # Volumes: 6 V = det[b-a, c-a, d-a] = orient(b, c, d, a).
    det, bound = orient(b, c, d, a)
    negative = int(np.count_nonzero(det < -bound))
    undecided = int(np.count_nonzero(np.abs(det) <= bound))
    if negative:
        i = int(np.argmin(det))
        problems.append(f"{negative} tets with negative volume (tet {i}: {det[i] / 6:.3g})")
    if undecided:
        notes.append(f"{undecided} tets too flat for a float sign")
    volume = float(np.sum(det) / 6)

    # Faces: face k of a tet leaves out vertex k; a face of one tet is a boundary face.
    faces = np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]],
                            tets[:, [0, 1, 2]]])
    opposite = np.concatenate([tets[:, 0], tets[:, 1], tets[:, 2], tets[:, 3]])
    keys = np.sort(faces, axis=1)
    uniq, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    if np.any(counts > 2):
        problems.append(f"{int(np.count_nonzero(counts > 2))} faces shared by three or more tets")
    once = counts[inverse] == 1
    boundary = {tuple(k): int(o) for k, o in zip(keys[once], opposite[once])}

    # The surface, matched to the mesh's vertices by exact coordinates.
    try:
        spts, sfaces = read_surface(surface_path)
    except (ReadError, OSError, ValueError) as e:
        msg = "; ".join(problems + notes)
        verdict = "FAIL" if problems else "PARTIAL"
        print(f"{verdict} {len(tets)} tets; surface {surface_path} not read ({e}): boundary not "
              f"compared" + (f"; {msg}" if msg else ""))
        return 1 if problems else 3
    index = {}
    for i, p in enumerate(map(tuple, pts)):
        index.setdefault(p, i)
    if len(index) != len(pts):
        problems.append(f"{len(pts) - len(index)} mesh vertices repeat another's coordinates")
    missing_v = [i for i, p in enumerate(map(tuple, spts)) if p not in index]
    if missing_v:
        problems.append(f"{len(missing_v)} surface vertices are not mesh vertices "
                        f"(first: {tuple(spts[missing_v[0]])})")
        print("FAIL " + "; ".join(problems))
        return 1
    to_mesh = np.array([index[p] for p in map(tuple, spts)], dtype=np.int64)
    if any(len(f) < 3 or min(f) < 0 or max(f) >= len(spts) for f in sfaces):
        print("FAIL the surface has a face with a vertex index out of range")
        return 1
    stris = [f for f in sfaces if len(f) == 3]
    spolys = [f for f in sfaces if len(f) > 3]
    stri_m = to_mesh[np.array(stris, dtype=np.int64).reshape(-1, 3)]
    skeys = [tuple(k) for k in np.sort(stri_m, axis=1)]
    sset = set(skeys)
    missing = [k for k in skeys if k not in boundary]

    # Polygons: the boundary faces on a polygon's vertices alone, oriented outward (the tet
    # behind), must be n - 2 triangles facing the polygon's way whose area vectors add up to
    # the polygon's.
    by_vertex = {}
    for k in boundary if spolys else ():
        for v in k:
            by_vertex.setdefault(v, []).append(k)
    on_poly, bad_poly = set(), []
    outward = []  # the polygons' boundary faces, oriented outward, for the volume
    for f in spolys:
        vs = [int(to_mesh[v]) for v in f]
        vset = set(vs)
        cover = {k for v in vs for k in by_vertex.get(v, []) if set(k) <= vset}
        P = pts[vs]
        newell = np.cross(P, np.roll(P, -1, axis=0)).sum(axis=0) / 2
        area = np.zeros(3)
        facing = True
        for k in cover:
            t = np.array(k, dtype=np.int64)
            det, _ = orient(pts[t[None, 0]], pts[t[None, 1]], pts[t[None, 2]], pts[[boundary[k]]])
            if det[0] < 0:
                t = t[[0, 2, 1]]
            a_vec = np.cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]) / 2
            facing &= float(np.dot(a_vec, newell)) > 0
            area += a_vec
            outward.append(t)
        scale = np.linalg.norm(newell)
        if (len(cover) != len(vs) - 2 or not facing or not scale > 0
                or np.linalg.norm(area - newell) > 1e-9 * scale or cover & on_poly):
            bad_poly.append(vs)
        on_poly |= cover
    if bad_poly:
        problems.append(f"{len(bad_poly)} surface polygons are not tiled by boundary faces on "
                        f"their vertices (first near {tuple(pts[bad_poly[0]].mean(axis=0))})")

    extra = [k for k in boundary if k not in sset and k not in on_poly]
    if missing:
        problems.append(f"{len(missing)} surface triangles are not boundary faces of the mesh")
    if extra:
        k = extra[0]
        problems.append(f"{len(extra)} boundary faces are not surface triangles "
                        f"(first near {tuple(pts[list(k)].mean(axis=0))})")

    # Orientation: the tet behind each surface triangle (p, q, r, counter-clockwise seen from
    # outside) lies on its inner side: det[p-o, q-o, r-o] > 0 for the opposite vertex o.
    matched = np.array([i for i, k in enumerate(skeys) if k in boundary], dtype=np.int64)
    if len(matched):
        opp = np.array([boundary[skeys[i]] for i in matched], dtype=np.int64)
        t = stri_m[matched]
        odet, obound = orient(pts[t[:, 0]], pts[t[:, 1]], pts[t[:, 2]], pts[opp])
        flipped = int(np.count_nonzero(odet < -obound))
        if flipped:
            problems.append(f"{flipped} boundary faces face the wrong way")

    # Volume: the surface's enclosed volume by the divergence theorem, about its centroid (a
    # polygon by its boundary faces, checked above to tile it).
    o = spts.mean(axis=0)
    all_tris = np.concatenate([stri_m.reshape(-1, 3),
                               np.array(outward, dtype=np.int64).reshape(-1, 3)])
    p, q, r = (pts[all_tris[:, k]] - o for k in range(3))
    enclosed = float(np.sum(np.einsum("ij,ij->i", p, np.cross(q, r))) / 6)
    rel = abs(volume - enclosed) / max(abs(enclosed), np.finfo(float).tiny)
    if rel > 1e-9:
        problems.append(f"tet volumes add up to {volume:.17g}, the surface encloses "
                        f"{enclosed:.17g} (relative difference {rel:.3g})")

    if problems:
        print("FAIL " + "; ".join(problems + notes))
        return 1
    print(f"ok {len(tets)} tets, all with positive volume"
          + (f" ({notes[0]})" if notes else "")
          + f"; {len(boundary)} boundary faces = the surface's {len(stris)} triangles"
          + (f" and {len(spolys)} polygons" if spolys else "") + ", oriented"
          f"; volume matches (relative {rel:.1g})")
    return 0


def main(argv):
    if len(argv) == 2 and argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(argv) != 3:
        print("usage: check-mesh.py MESH SURFACE (--help for more)", file=sys.stderr)
        return 2
    for f in argv[1:]:
        if not os.path.isfile(f):
            print(f"check-mesh.py: error: no file {f}", file=sys.stderr)
            return 2
    return check(argv[1], argv[2])


if __name__ == "__main__":
    sys.exit(main(sys.argv))
