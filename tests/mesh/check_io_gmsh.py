#!/usr/bin/python3
"""Has the gmsh binary read the .msh files io_roundtrip_writer wrote.

    /usr/bin/python3 check_io_gmsh.py GMSH DIR

For each file: `gmsh -check FILE` must report the right numbers of nodes and elements and no
error or warning (gmsh exits 0 even on a malformed file, so its log is what is checked); then
`gmsh FILE -0 -o OUT` re-saves it, and the re-saved file must hold the same physical groups with
the same number of elements each. A missing gmsh is a failure, not a skip.
"""
import collections
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

# file: (nodes, elements, {(dim, physical tag, name): element count})
EXPECTED = {
    "cube.msh": (9, 24, {(2, 3, "boundary_3"): 4, (2, 4, "boundary_4"): 8,
                         (3, 1, "region_1"): 6, (3, 2, "region_2"): 6}),
    "surface.msh": (8, 12, {(2, 3, "boundary_3"): 4, (2, 4, "boundary_4"): 8}),
}


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout + p.stderr


def physical_counts(msh_text):
    """{(dim, tag, name): elements} of an ASCII .msh 4.1 file, read with a small parser so the
    check depends on gmsh alone."""
    names = {}
    sec = msh_text.split("$PhysicalNames")[1].split("$EndPhysicalNames")[0].strip().splitlines()
    for line in sec[1:]:
        dim, tag, name = line.split(maxsplit=2)
        names[(int(dim), int(tag))] = name.strip('"')
    ent = msh_text.split("$Entities")[1].split("$EndEntities")[0].split()
    counts = [int(x) for x in ent[:4]]
    pos, phys = 4, {}
    for dim in range(4):
        for _ in range(counts[dim]):
            tag = int(ent[pos]); pos += 1 + (3 if dim == 0 else 6)
            n = int(ent[pos]); pos += 1
            tags = [int(x) for x in ent[pos:pos + n]]; pos += n
            if dim > 0:
                nb = int(ent[pos]); pos += 1 + nb
            if tags:
                phys[(dim, tag)] = tags[0]
    lines = [l for l in msh_text.split("$Elements")[1].split("$EndElements")[0].splitlines()
             if l.strip()]
    out = collections.Counter()
    nblocks = int(lines[0].split()[0])
    k = 1
    for _ in range(nblocks):
        dim, tag, _type, n = (int(x) for x in lines[k].split())
        k += 1 + n
        if (dim, tag) in phys:
            p = phys[(dim, tag)]
            out[(dim, p, names.get((dim, p), ""))] += n
    return dict(out)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: check_io_gmsh.py GMSH DIR")
    gmsh = shutil.which(sys.argv[1])
    if gmsh is None:
        sys.exit(f"gmsh not found ({sys.argv[1]!r}): install the gmsh package")
    d = pathlib.Path(sys.argv[2])
    failed = 0
    for name, (nodes, elements, groups) in EXPECTED.items():
        f = d / name
        problems = []
        rc, log = run([gmsh, "-check", str(f)])
        if rc != 0:
            problems.append(f"gmsh -check exited with {rc}")
        bad = [l for l in log.splitlines() if l.startswith(("Error", "Warning"))]
        if bad:
            problems.append("gmsh reported: " + " | ".join(bad))
        n = re.search(r"^Info\s*:\s*(\d+) nodes$", log, re.M)
        e = re.search(r"^Info\s*:\s*(\d+) elements$", log, re.M)
        if not n or int(n.group(1)) != nodes:
            problems.append(f"expected {nodes} nodes, gmsh read {n.group(1) if n else 'none'}")
        if not e or int(e.group(1)) != elements:
            problems.append(f"expected {elements} elements, gmsh read {e.group(1) if e else 'none'}")
        if "Checking mesh coherence" not in log:
            problems.append("gmsh did not get to check the mesh")
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "resaved.msh"
            rc, log2 = run([gmsh, str(f), "-0", "-o", str(out), "-format", "msh41"])
            if rc != 0 or not out.exists():
                problems.append(f"gmsh could not re-save the file (exit {rc})")
            else:
                got = physical_counts(out.read_text())
                if got != groups:
                    problems.append(f"physical groups after gmsh re-saved the file: {got}, want {groups}")
        if problems:
            failed += 1
            print(f"FAILED  {name}: " + "; ".join(problems))
            print(log)
        else:
            print(f"ok      {name}: gmsh read {nodes} nodes, {elements} elements, groups {groups}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
