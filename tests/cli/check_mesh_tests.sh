#!/usr/bin/env bash
# scripts/check-mesh.py, the independent checker of the corpus test, on surfaces with polygons:
# a mesh of an L-shaped prism (two non-convex hexagons, six quads) passes against its surface,
# and fails against the surface with one polygon turned round or one vertex left out; an ASCII
# PLY with an edge element (meshio cannot read it) is compared too.
# usage: check_mesh_tests.sh TETFRONT REPO WORK_DIR (needs Debian's python3-meshio and numpy,
# which scripts/install-deps installs; without them the test fails, it is not skipped)
set -u
tetfront=$1 repo=$2 work=$3
python=/usr/bin/python3 check="$repo/scripts/check-mesh.py" surface="$repo/tests/data/io/good/l_prism_poly.off"
rm -rf "$work" && mkdir -p "$work"
failures=0
expect() {  # expect STATUS VERDICT DESCRIPTION SURFACE
  local got=0
  "$python" "$check" "$work/l.vtu" "$4" >"$work/out.txt" 2>&1 || got=$?
  if [ "$got" -ne "$1" ] || ! grep -q "^$2" "$work/out.txt"; then
    echo "FAIL: $3: exit $got (expected $1), output:"; sed 's/^/  | /' "$work/out.txt"
    failures=$((failures + 1))
  fi
}
"$tetfront" mesh "$surface" -o "$work/l.vtu" -q || { echo "FAIL: tetfront mesh $surface"; exit 1; }
expect 0 "ok .* 8 polygons, oriented" "the mesh against its own surface" "$surface"
sed 's/^6 5 4 3 2 1 0$/6 0 1 2 3 4 5/' "$surface" >"$work/flipped.off"
expect 1 "FAIL 1 surface polygons are not tiled" "the bottom hexagon turned round" "$work/flipped.off"
sed 's/^6 5 4 3 2 1 0$/5 5 4 3 2 1/' "$surface" >"$work/dropped.off"
expect 1 "FAIL 1 surface polygons are not tiled" "the bottom hexagon without vertex 0" "$work/dropped.off"
# An ASCII PLY with an element meshio refuses (edges) is read by the checker's own reader.
ply="$repo/tests/data/io/good/tetra_edges.ply"
"$tetfront" mesh "$ply" -o "$work/t.vtu" -q || { echo "FAIL: tetfront mesh $ply"; exit 1; }
got=0
"$python" "$check" "$work/t.vtu" "$ply" >"$work/out.txt" 2>&1 || got=$?
if [ "$got" -ne 0 ] || ! grep -q "^ok 1 tets.* 4 triangles, oriented" "$work/out.txt"; then
  echo "FAIL: the tetrahedron of $ply: exit $got, output:"; sed 's/^/  | /' "$work/out.txt"
  failures=$((failures + 1))
fi
cmp -s "$surface" "$work/flipped.off" && { echo "FAIL: the flipped surface is the surface"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] && echo "check-mesh.py: 4 verdicts as expected"
exit $((failures > 0))
