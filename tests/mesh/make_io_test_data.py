#!/usr/bin/python3
"""Writes tests/data/io/: small good files of every format read (good/), and broken ones (bad/),
each with one defect that test_io.cpp expects a given IoError for (line and message there).

    /usr/bin/python3 tests/mesh/make_io_test_data.py

The files are kept in the repository; this script says how they were made and remakes them.
good/gmsh_* come from the gmsh binary and good/meshio_* from meshio (real writers of those
formats); the rest is written here. bad/fuzz-* are inputs the fuzzer found (not made here).

Every good file holds the same box (CUBE_POINTS, CUBE_TRIANGLES; labels CUBE_LABELS where the
format has labels), so the unit test compares each against one expectation. The coordinates are
float32-exact so that binary STL (float32) holds the same box.
"""
import pathlib
import struct
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1] / "data" / "io"
GOOD, BAD = ROOT / "good", ROOT / "bad"

XS, YS, ZS = (0.5, 1.0), (-0.25, 3.0), (0.0, 0.375)
CUBE_POINTS = [(XS[i & 1], YS[(i >> 1) & 1], ZS[i >> 2]) for i in range(8)]
# Outward triangles, two per face: x = lo, x = hi, y = lo, y = hi, z = lo, z = hi.
CUBE_TRIANGLES = [(0, 6, 2), (0, 4, 6), (1, 3, 7), (1, 7, 5), (0, 1, 5), (0, 5, 4),
                  (2, 7, 3), (2, 6, 7), (0, 3, 1), (0, 2, 3), (4, 5, 7), (4, 7, 6)]
CUBE_LABELS = [3] * 4 + [4] * 8
# Six tets around the diagonal 0-7 (all positively oriented), regions 1 and 2.
CUBE_TETS = [(0, 1, 3, 7), (0, 3, 2, 7), (0, 2, 6, 7), (0, 6, 4, 7), (0, 4, 5, 7), (0, 5, 1, 7)]
CUBE_REGIONS = [1, 1, 1, 2, 2, 2]


def fmt(x):
    return repr(float(x))


def write(path, text):
    path.write_bytes(text.encode() if isinstance(text, str) else text)


# --------------------------------------------------------------------------- good files

def off_text(header="OFF"):
    lines = [header, f"{len(CUBE_POINTS)} {len(CUBE_TRIANGLES)} 0"]
    lines += [" ".join(fmt(c) for c in p) for p in CUBE_POINTS]
    lines += [f"3 {a} {b} {c}" for a, b, c in CUBE_TRIANGLES]
    return "\n".join(lines) + "\n"


def stl_ascii_text():
    out = ["solid box with a name"]
    for t in CUBE_TRIANGLES:
        out += ["  facet normal 0 0 0", "    outer loop"]
        out += ["      vertex " + " ".join(fmt(c) for c in CUBE_POINTS[i]) for i in t]
        out += ["    endloop", "  endfacet"]
    out.append("endsolid box with a name")
    return "\n".join(out) + "\n"


def stl_binary_bytes(header=b"solid binary files may start with solid too", bad=None):
    b = header.ljust(80, b" ") + struct.pack("<I", len(CUBE_TRIANGLES))
    for k, t in enumerate(CUBE_TRIANGLES):
        coords = [c for i in t for c in CUBE_POINTS[i]]
        if bad is not None and k == bad:
            coords[4] = float("nan")
        b += struct.pack("<12fH", 0, 0, 0, *coords, 0)
    return b


def ply_header(encoding, vertex_type="float", extra=True, nv=8, nf=12):
    h = ["ply", f"format {encoding} 1.0", "comment made by make_io_test_data.py",
         "obj_info a box", f"element vertex {nv}",
         f"property {vertex_type} x", f"property {vertex_type} y", f"property {vertex_type} z"]
    if extra:
        h += ["property float nx", "property uchar red", "property list uchar int texture"]
    h += [f"element face {nf}", "property list uchar int vertex_indices"]
    if extra:
        h += ["property int material", "element edge 1", "property int vertex1",
              "property int vertex2"]
    h.append("end_header")
    return "\n".join(h) + "\n"


def ply_ascii_text():
    body = [" ".join(fmt(c) for c in p) + " 0.5 255 2 7 8" for p in CUBE_POINTS]
    body += [f"3 {a} {b} {c} 9" for a, b, c in CUBE_TRIANGLES]
    body.append("0 1")
    return ply_header("ascii") + "\n".join(body) + "\n"


def ply_binary_bytes(big, vertex_type="double", bad_vertex=None, cut=0):
    e = ">" if big else "<"
    c = "d" if vertex_type == "double" else "f"
    b = ply_header("binary_big_endian" if big else "binary_little_endian", vertex_type).encode()
    for k, p in enumerate(CUBE_POINTS):
        q = list(p)
        if k == bad_vertex:
            q[2] = float("inf")
        b += struct.pack(e + 3 * c + "fBB2i", *q, 0.5, 255, 2, 7, 8)
    for t in CUBE_TRIANGLES:
        b += struct.pack(e + "B3ii", 3, *t, 9)
    b += struct.pack(e + "2i", 0, 1)
    return b[:len(b) - cut] if cut else b


def obj_text():
    out = ["# a box", "mtllib box.mtl", "o box", "g sides"]
    out += ["v " + " ".join(fmt(c) for c in p) for p in CUBE_POINTS[:4]]
    out += ["vt 0 0", "vt 1 0", "vn 0 0 1", "s off", "usemtl grey"]
    out += ["v " + " ".join(fmt(c) for c in p) + "  # with a comment" for p in CUBE_POINTS[4:]]
    forms = [lambda i: f"{i + 1}", lambda i: f"{i + 1}/1", lambda i: f"{i + 1}/2/1",
             lambda i: f"{i + 1}//1", lambda i: f"{i - 8}"]  # the last: relative to vertex 8
    for k, t in enumerate(CUBE_TRIANGLES):
        out.append("f " + " ".join(forms[(k + j) % len(forms)](i) for j, i in enumerate(t)))
    return "\n".join(out) + "\n"


def medit_text():
    out = ["# a box, in the variants Medit readers meet", "meshversionformatted", "2",
           "Dimension", "3", "", "Vertices", "8"]
    out += [" ".join(fmt(c) for c in p) + " 0" for p in CUBE_POINTS]
    out += ["Edges 1", "1 2 0", "Corners", "2", "1", "2", "TRIANGLES", "12"]
    out += [f"{a + 1} {b + 1} {c + 1} {l}" for (a, b, c), l in zip(CUBE_TRIANGLES, CUBE_LABELS)]
    out += ["Tetrahedra  # comment after a keyword", "6"]
    out += [" ".join(str(i + 1) for i in t) + f" {r}" for t, r in zip(CUBE_TETS, CUBE_REGIONS)]
    out.append("End")
    return "\n".join(out) + "\n"


def msh_text():
    """Gmsh 4.1 by hand, with what a reader has to cope with: sparse node tags in two blocks
    (one parametric), point and line elements to skip, an entity without a physical group
    (label = entity tag), an entity with two physical tags (the first counts), a section to
    skip."""
    tags = [10, 20, 30, 40, 51, 52, 53, 1000]
    t = lambda i: tags[i]
    tri3 = [k for k, l in enumerate(CUBE_LABELS) if l == 3]
    tri4 = [k for k, l in enumerate(CUBE_LABELS) if l == 4]
    out = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat",
           "$Comments", "anything $Nodes here is skipped", "$EndComments",
           "$PhysicalNames", "3", '2 3 "wall with blanks"', '3 1 "region_1"', '3 2 "inside"',
           "$EndPhysicalNames",
           "$Entities", "1 1 2 2",
           "1 0.5 -0.25 0 0",
           "1 0.5 -0.25 0 1 -0.25 0 0 2 1 -2",
           "7 0.5 -0.25 0 1 3 0.375 1 3 0",
           "4 0.5 -0.25 0 1 3 0.375 0 0",
           "1 0.5 -0.25 0 1 3 0.375 2 1 5 1 7",
           "2 0.5 -0.25 0 1 3 0.375 1 2 2 7 4",
           "$EndEntities",
           "$Nodes", f"2 8 10 1000",
           "2 7 1 4"] + [str(t(i)) for i in range(4)] + \
          [" ".join(fmt(c) for c in CUBE_POINTS[i]) + " 0.25 0.75" for i in range(4)] + \
          ["3 1 0 4"] + [str(t(i)) for i in range(4, 8)] + \
          [" ".join(fmt(c) for c in CUBE_POINTS[i]) for i in range(4, 8)] + ["$EndNodes"]
    blocks = [("0 1 15 1", ["1 10"]), ("1 1 1 2", ["2 10 20", "3 20 40"])]
    blocks.append((f"2 7 2 {len(tri3)}",
                   [f"{100 + k} " + " ".join(str(t(i)) for i in CUBE_TRIANGLES[k]) for k in tri3]))
    blocks.append((f"2 4 2 {len(tri4)}",
                   [f"{200 + k} " + " ".join(str(t(i)) for i in CUBE_TRIANGLES[k]) for k in tri4]))
    blocks.append(("3 1 4 3", [f"{300 + k} " + " ".join(str(t(i)) for i in CUBE_TETS[k])
                               for k in range(3)]))
    blocks.append(("3 2 4 3", [f"{300 + k} " + " ".join(str(t(i)) for i in CUBE_TETS[k])
                               for k in range(3, 6)]))
    n = sum(len(b[1]) for b in blocks)
    out += ["$Elements", f"{len(blocks)} {n} 1 305"]
    for head, lines in blocks:
        out += [head] + lines
    out += ["$EndElements", "$NodeData", "1", '"x"', "$EndNodeData"]
    return "\n".join(out) + "\n"


def frt_text():
    out = ["8 12"] + [" ".join(fmt(c) for c in p) for p in CUBE_POINTS]
    out += [f"{a + 1} {b + 1} {c + 1} {l}" for (a, b, c), l in zip(CUBE_TRIANGLES, CUBE_LABELS)]
    return "\n".join(out) + "\n"


def make_good():
    GOOD.mkdir(parents=True, exist_ok=True)
    write(GOOD / "cube.off", off_text().replace("OFF\n", "OFF\n# a box\n\n", 1))
    colours = off_text("COFF").splitlines()
    colours = [colours[0] + " " + colours[1]] + \
              [l + " 0.1 0.2 0.3 1.0" for l in colours[2:10]] + \
              [l + " 255 0 0  # red" for l in colours[10:]]
    write(GOOD / "cube_colour.off", "\n".join(colours) + "\n")
    write(GOOD / "cube_ascii.stl", stl_ascii_text())
    write(GOOD / "cube_binary.stl", stl_binary_bytes())
    write(GOOD / "cube.obj", obj_text())
    write(GOOD / "cube_ascii.ply", ply_ascii_text())
    write(GOOD / "cube_le.ply", ply_binary_bytes(False, "double"))
    write(GOOD / "cube_be.ply", ply_binary_bytes(True, "float"))
    write(GOOD / "cube.mesh", medit_text())
    write(GOOD / "cube.msh", msh_text())
    write(GOOD / "cube.frt", frt_text())
    write(GOOD / "cube.front", frt_text())


def make_by_tools():
    """Files written by other programs: gmsh meshes a box itself; meshio writes the box."""
    import meshio
    import numpy as np
    geo = """SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 2, 3};
Physical Surface("walls", 5) = {1, 2, 3, 4};
Physical Surface(6) = {5, 6};
Physical Volume("solid", 9) = {1};
Mesh.MeshSizeMin = 2;
Mesh.MeshSizeMax = 4;
"""
    with tempfile.TemporaryDirectory() as tmp:
        g = pathlib.Path(tmp) / "box.geo"
        g.write_text(geo)
        for out, fmt_ in (("gmsh_box.msh", "msh41"), ("gmsh_box.mesh", "mesh")):
            subprocess.run(["gmsh", str(g), "-3", "-format", fmt_, "-o", str(GOOD / out)],
                           check=True, capture_output=True)
    pts = np.array(CUBE_POINTS, dtype=float)
    tris = np.array(CUBE_TRIANGLES)
    surf = meshio.Mesh(pts, [("triangle", tris)],
                       cell_data={"medit:ref": [np.array(CUBE_LABELS)],
                                  "gmsh:physical": [np.array(CUBE_LABELS)],
                                  "gmsh:geometrical": [np.array(CUBE_LABELS)]})
    for name, kw in (("meshio_cube.off", {}), ("meshio_cube.obj", {}),
                     ("meshio_cube_ascii.stl", {"binary": False}),
                     ("meshio_cube_binary.stl", {"binary": True}),
                     ("meshio_cube_ascii.ply", {"binary": False}),
                     ("meshio_cube_binary.ply", {"binary": True}),
                     ("meshio_cube.mesh", {}),
                     ("meshio_cube.msh", {"file_format": "gmsh", "binary": False})):
        m = surf if not name.endswith((".off", ".obj", ".stl", ".ply")) else \
            meshio.Mesh(pts, [("triangle", tris)])
        meshio.write(str(GOOD / name), m, **kw)
    # ".msh" is also ANSYS Fluent's extension: that must be refused clearly, not misread.
    meshio.write(str(BAD / "msh_ansys.msh"), meshio.Mesh(pts, [("triangle", tris)]),
                 file_format="ansys", binary=False)


# --------------------------------------------------------------------------- bad files

def lines(*ls):
    return "\n".join(ls) + "\n"


def make_bad():
    BAD.mkdir(parents=True, exist_ok=True)
    off = off_text().splitlines()  # line k of the file is off[k - 1]
    b = {}
    b["off_empty.off"] = ""
    b["off_only_comments.off"] = lines("# nothing", "", "   # here")
    b["off_quad.off"] = lines(*off[:10], "4 0 1 2 3", *off[11:])                     # line 11
    b["off_short_vertex.off"] = lines(*off[:3], "0.5 -0.25", *off[4:])                # line 4
    b["off_index_range.off"] = lines(*off[:12], "3 0 1 9", *off[13:])                 # line 13
    b["off_nan.off"] = lines(*off[:3], "0.5 nan 0", *off[4:])                         # line 4
    b["off_overflow.off"] = lines(*off[:4], "1e999 0 0", *off[5:])                    # line 5
    b["off_truncated_vertices.off"] = lines(*off[:5])                                 # line 5
    b["off_truncated_faces.off"] = lines(*off[:14])                                   # line 14
    b["off_huge_count.off"] = lines("OFF", "1000000000000 1 0", "0 0 0", "3 0 0 0")   # line 2
    b["off_non_numeric.off"] = lines(*off[:2], "0.5 zero 0", *off[3:])                # line 3
    b["off_bad_header.off"] = lines("OFFICE", *off[1:])                               # line 1
    b["off_4d.off"] = lines("4OFF", *off[1:])
    b["off_binary.off"] = "OFF BINARY\n\x00\x00\x00\x08"
    b["off_counts.off"] = lines("OFF", "8")                                           # line 2
    b["off_negative_count.off"] = lines("OFF", "-3 1 0", "0 0 0")                     # line 2
    b["off_index_text.off"] = lines(*off[:12], "3 0 one 2", *off[13:])                # line 13

    stl = stl_ascii_text().splitlines()  # facet k: lines 2 + 7k .. 8 + 7k
    b["stl_ascii_truncated.stl"] = lines(*stl[:12])                                   # facet 1
    b["stl_ascii_no_endsolid.stl"] = lines(*stl[:-1])
    b["stl_ascii_bad_keyword.stl"] = lines(*stl[:3], "      vertx 0.5 -0.25 0", *stl[4:])  # 4
    b["stl_ascii_nan.stl"] = lines(*stl[:10], "      vertex 0.5 NaN 0", *stl[11:])  # line 11
    b["stl_ascii_quad.stl"] = lines(*stl[:6], "      vertex 1 1 1", *stl[6:])        # line 7
    b["stl_ascii_bad_number.stl"] = lines(*stl[:4], "      vertex 0.5 -0.25 0,375", *stl[5:])
    b["stl_binary_truncated.stl"] = stl_binary_bytes(header=b"binary")[:84 + 50 * 5]
    b["stl_binary_nan.stl"] = stl_binary_bytes(header=b"binary", bad=2)
    b["stl_garbage.stl"] = "hello\n"
    b["stl_two_solids_bad.stl"] = lines(*stl, "soil")

    obj = obj_text().splitlines()
    fl = next(i for i, l in enumerate(obj) if l.startswith("f "))  # first face: line fl + 1
    b["obj_quad.obj"] = lines(*obj[:fl], "f 1 2 3 4", *obj[fl + 1:])
    b["obj_index_zero.obj"] = lines(*obj[:fl], "f 0 1 2", *obj[fl + 1:])
    b["obj_index_range.obj"] = lines(*obj[:fl + 2], "f 1 2 9", *obj[fl + 3:])
    b["obj_negative_range.obj"] = lines(*obj[:fl], "f -1 -2 -9", *obj[fl + 1:])
    b["obj_unknown.obj"] = lines(*obj[:3], "curv 0 1 1 2", *obj[3:])
    b["obj_bad_ref.obj"] = lines(*obj[:fl], "f 1/1/1/1 2 3", *obj[fl + 1:])
    b["obj_short_vertex.obj"] = lines(*obj[:4], "v 1 2", *obj[5:])
    b["obj_inf.obj"] = lines(*obj[:5], "v 0.5 inf 0", *obj[6:])
    b["obj_no_vertices_yet.obj"] = lines("f -1 -2 -3")

    ply = ply_ascii_text().splitlines()
    body = ply.index("end_header") + 1  # file line of vertex 0: body + 1
    b["ply_no_magic.ply"] = lines("plyx", *ply[1:])
    b["ply_no_end_header.ply"] = lines(*ply[:body - 1])
    b["ply_quad.ply"] = lines(*ply[:body + 8], "4 0 1 2 3 9", *ply[body + 9:])
    b["ply_binary_truncated.ply"] = ply_binary_bytes(False, cut=30)
    b["ply_index_range.ply"] = lines(*ply[:body + 11], "3 0 1 8 9", *ply[body + 12:])
    b["ply_unknown_type.ply"] = lines(*[l.replace("float x", "float128 x") for l in ply])
    b["ply_missing_x.ply"] = lines(*[l.replace("float x", "float w") for l in ply])
    b["ply_huge_count.ply"] = lines(*[l.replace("element vertex 8", "element vertex 1000000000000")
                                      for l in ply])
    b["ply_bad_format.ply"] = lines(*[l.replace("format ascii", "format binary_middle_endian")
                                      for l in ply])
    b["ply_binary_inf.ply"] = ply_binary_bytes(True, "float", bad_vertex=1)
    b["ply_no_face.ply"] = lines("ply", "format ascii 1.0", "element vertex 1", "property float x",
                                 "property float y", "property float z", "end_header", "0 0 0")
    b["ply_bad_number.ply"] = lines(*ply[:body + 2], "1 3 abc 0.5 255 2 7 8", *ply[body + 3:])
    b["ply_float_indices.ply"] = lines(*[l.replace("list uchar int vertex_indices",
                                                   "list uchar float vertex_indices") for l in ply])
    b["ply_truncated_ascii.ply"] = lines(*ply[:body + 10])

    med = medit_text().splitlines()
    vl = med.index("Vertices")  # count on file line vl + 2, vertex k on vl + 3 + k
    tl = med.index("Tetrahedra  # comment after a keyword")
    b["mesh_dim2.mesh"] = lines(*med[:4], "2", *med[5:])                              # line 5
    b["mesh_truncated.mesh"] = lines(*med[:vl + 7])
    b["mesh_tet_range.mesh"] = lines(*med[:tl + 3], "1 2 9 8 1", *med[tl + 4:])
    b["mesh_unknown.mesh"] = lines(*med[:vl], "Foo 3", *med[vl:])
    b["mesh_no_end.mesh"] = lines(*med[:-1])
    b["mesh_nan.mesh"] = lines(*med[:vl + 4], "1 -0.25 nan 0", *med[vl + 5:])
    b["mesh_quads.mesh"] = lines(*med[:-1], "Quadrilaterals", "1", "1 2 4 3 0", "End")
    b["mesh_version.mesh"] = lines("MeshVersionFormatted 7", *med[3:])
    b["mesh_not_medit.mesh"] = lines(*med[vl:])
    b["mesh_no_tets.mesh"] = lines(*med[:tl], "End")
    b["mesh_huge.mesh"] = lines("MeshVersionFormatted 2", "Dimension 3", "Vertices",
                                "1000000000000", "0 0 0 0", "End")
    b["mesh_label_range.mesh"] = lines(*med[:tl + 2], "1 2 4 8 99999999999", *med[tl + 3:])
    b["mesh_index_text.mesh"] = lines(*med[:tl + 2], "1 2 x 8 1", *med[tl + 3:])

    msh = msh_text().splitlines()
    nodes = msh.index("$Nodes")
    elems = msh.index("$Elements")
    first_tri = elems + 8  # "100 ..." line of the first triangle block (0-based index)
    b["msh_v22.msh"] = lines("$MeshFormat", "2.2 0 8", "$EndMeshFormat")
    b["msh_binary.msh"] = lines("$MeshFormat", "4.1 1 8") + "\x01\x00\x00\x00"
    b["msh_missing_node.msh"] = lines(*msh[:first_tri], "100 10 99 30", *msh[first_tri + 1:])
    b["msh_truncated.msh"] = lines(*msh[:nodes + 8])
    b["msh_count_mismatch.msh"] = lines(*[("1 8 10 1000" if l == "2 8 10 1000" else l) for l in msh])
    end_nodes = msh.index("$EndNodes")
    b["msh_wrong_end.msh"] = lines(*msh[:end_nodes], "0 0 0", *msh[end_nodes:])
    b["msh_quad.msh"] = lines(*msh[:elems + 2], "2 7 3 1", "99 10 20 40 30", *msh[elems + 2:])
    b["msh_huge.msh"] = lines("$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$Nodes",
                              "1 1000000000000 1 1000000000000", "3 1 0 1", "1", "0 0 0",
                              "$EndNodes")
    b["msh_duplicate_node.msh"] = lines(*[("1000" if l == "53" else l) for l in msh])
    b["msh_no_format.msh"] = lines(*msh[nodes:])
    b["msh_unterminated.msh"] = lines(*msh[:3], "$Comments", "never ends")
    b["msh_nan.msh"] = lines(*msh[:nodes + 8], "1 3 -nan 0.25 0.75", *msh[nodes + 9:])
    b["msh_no_tets.msh"] = lines(*msh[:elems], "$Elements", "1 1 1 1", "2 7 2 1", "1 10 20 30",
                                 "$EndElements")
    b["msh_bad_name.msh"] = lines(*[l.replace('"inside"', "inside") for l in msh])

    frt = frt_text().splitlines()
    b["frt_index_range.frt"] = lines(*frt[:10], "1 2 9 3", *frt[11:])                 # line 11
    b["frt_truncated.frt"] = lines(*frt[:15])
    b["frt_extra.frt"] = lines(*frt[:9], "1 2 3 4 5", *frt[10:])                      # line 10
    b["frt_nan.frt"] = lines(*frt[:2], "inf 0 0", *frt[3:])                           # line 3
    b["frt_huge.frt"] = lines("1000000000000 2", "0 0 0")
    b["frt_header.frt"] = lines("8", *frt[1:])
    b["frt_label.front"] = lines(*frt[:9], "1 2 3 abc", *frt[10:])                    # line 10
    b["frt_vertex_count.frt"] = lines(*frt[:3], "0 0 0 0", *frt[4:])                  # line 4
    for name, content in b.items():
        write(BAD / name, content)


if __name__ == "__main__":
    make_good()
    make_bad()
    if "--no-tools" not in sys.argv:
        make_by_tools()
