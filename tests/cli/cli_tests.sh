#!/usr/bin/env bash
# The command line, end to end: verdicts, exit codes, and no output file on failure.
# usage: cli_tests.sh TETFRONT DATA_DIR WORK_DIR
set -u
tetfront=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
failures=0 passed=0
expect() {  # expect STATUS DESCRIPTION -- COMMAND...
  local want=$1 what=$2; shift 3
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; sed 's/^/  | /' "$work/err.txt" | head -5
    failures=$((failures + 1))
  else
    passed=$((passed + 1))
  fi
}
no_file() {
  if [ -e "$1" ]; then echo "FAIL: $2: $1 was written"; failures=$((failures + 1)); else passed=$((passed + 1)); fi
}
has() {
  if grep -q "$2" "$work/$1"; then passed=$((passed + 1)); else
    echo "FAIL: expected '$2' in $1:"; sed 's/^/  | /' "$work/$1" | head -5; failures=$((failures + 1)); fi
}

# A good closed surface passes info; meshing it writes a mesh that check certifies.
expect 0 "info on a closed cube" -- "$tetfront" info "$data/good/cube.off"
has out.txt "valid"
expect 0 "mesh a cube with aft" -- "$tetfront" mesh "$data/good/cube.off" -o "$work/cube.mesh" --mesher aft --leftover "$work/left.off" --stats "$work/stats.json"
expect 0 "check the aft mesh against its surface" -- "$tetfront" check "$work/cube.mesh" --surface "$data/good/cube.off"
expect 0 "mesh a cube with cgal-mesh3 into VTU" -- "$tetfront" mesh "$data/good/cube.off" -o "$work/cube.vtu" --mesher cgal-mesh3
has out.txt "surface not kept"
expect 0 "mesh a cube with the default (aft+delaunay)" -- "$tetfront" mesh "$data/good/cube.off" -o "$work/cube_default.mesh" --stats "$work/stats_default.json"
has out.txt "0 front faces left"
has stats_default.json '"mesher": "aft+delaunay"'
expect 0 "check the default mesh against its surface" -- "$tetfront" check "$work/cube_default.mesh" --surface "$data/good/cube.off"
expect 0 "mesh a cube with the Delaunay method alone" -- "$tetfront" mesh "$data/good/cube.off" -o "$work/cube_dt.mesh" --mesher delaunay --stats "$work/stats_dt.json"
# Every key once (the mesher's own "seconds" was written a second time).
for j in stats_default.json stats_dt.json; do
  if [ "$(grep -c '"seconds"' "$work/$j")" -eq 1 ]; then passed=$((passed + 1)); else
    echo "FAIL: $j: \"seconds\" is not there exactly once"; failures=$((failures + 1)); fi
done
expect 0 "check the Delaunay mesh against its surface" -- "$tetfront" check "$work/cube_dt.mesh" --surface "$data/good/cube.off"
# A surface no attempt keeps (needle fans, with the conformity recovery's room-making off:
# placement_floor = 0, and the AFT's first round at 0.1 as before 0.05; the defaults keep it):
# refused with no file, or with --split-surface a mesh whose boundary refines it, said on
# stderr even with -q.
printf '[mesher]\nplacement_floor = 0\nfirst_round_quality = 0.1\n' > "$work/floor0.toml"
expect 0 "the default keeps the needle prism" -- "$tetfront" mesh "$data/good/needle_prism.off" -o "$work/needle_kept.mesh" -q
expect 0 "check the needle prism's mesh against its surface" -- "$tetfront" check "$work/needle_kept.mesh" --surface "$data/good/needle_prism.off"
expect 1 "refuses a surface it cannot keep" -- "$tetfront" mesh "$data/good/needle_prism.off" -o "$work/needle.mesh" --config "$work/floor0.toml"
has err.txt "split-surface"
no_file "$work/needle.mesh" "a refused surface"
expect 0 "--split-surface meshes it" -- "$tetfront" mesh "$data/good/needle_prism.off" -o "$work/needle.mesh" --config "$work/floor0.toml" --split-surface -q
has err.txt "the surface is split"
expect 1 "the split mesh is not the surface itself" -- "$tetfront" check "$work/needle.mesh" --surface "$data/good/needle_prism.off"
expect 0 "the split mesh refines the surface" -- "$tetfront" check "$work/needle.mesh" --surface "$data/good/needle_prism.off" --refinement
has out.txt "surface triangles split"
expect 1 "a cube mesh does not refine the needle prism" -- "$tetfront" check "$work/cube_default.mesh" --surface "$data/good/needle_prism.off" --refinement
expect 1 "--refinement needs --surface" -- "$tetfront" check "$work/needle.mesh" --refinement
expect 1 "delaunay takes no coarsening" -- "$tetfront" mesh "$data/good/cube.off" -o "$work/cube_dk.mesh" --mesher delaunay -k 1.2
no_file "$work/cube_dk.mesh" "delaunay with a coarsening factor"

# The comparison meshers keep the surface: check certifies their meshes against it.
for m in gmsh-delaunay gmsh-hxt netgen tetgen; do
  expect 0 "mesh a cube with $m" -- "$tetfront" mesh "$data/good/cube.off" -o "$work/cube_$m.mesh" --mesher "$m" --stats "$work/stats_$m.json"
  expect 0 "check the $m mesh against its surface" -- "$tetfront" check "$work/cube_$m.mesh" --surface "$data/good/cube.off"
done
has stats_tetgen.json "tetgen_time_s"
printf '[mesher]\nstrategy = "tetgen"\nswitches = "-pYqQ1.4"\nbinary = "no-such-tetgen"\n' > "$work/tetgen.toml"
expect 1 "a missing tetgen program is a config error" -- "$tetfront" mesh "$data/good/cube.off" -o "$work/tg.mesh" --config "$work/tetgen.toml"
has err.txt "tetgen.toml:4: mesh_tetgen: the TetGen program 'no-such-tetgen' was not found on PATH"
no_file "$work/tg.mesh" "missing tetgen"

# Built-in surfaces to files: valid, and the AFT closes them with a certified mesh.
expect 0 "surface box" -- "$tetfront" surface box --n 6 -o "$work/box6.off"
has out.txt "432 triangles"
expect 0 "info on the written box" -- "$tetfront" info "$work/box6.off"
expect 0 "surface sphere as STL" -- "$tetfront" surface sphere --level 2 -o "$work/sphere2.stl"
expect 0 "info on the written sphere" -- "$tetfront" info "$work/sphere2.stl"
expect 0 "aft closes the box" -- "$tetfront" mesh "$work/box6.off" -o "$work/box6.mesh" --mesher aft -k 1.2 --leftover "$work/box6_left.off"
has out.txt "0 front faces left"
expect 1 "surface refuses an unknown kind" -- "$tetfront" surface cone -o "$work/cone.off"
has err.txt "unknown surface 'cone'"
no_file "$work/cone.off" "unknown surface"
expect 1 "surface refuses a bad size" -- "$tetfront" surface box --n 0 -o "$work/box0.off"
no_file "$work/box0.off" "bad box size"

# An open surface (one triangle removed): info says why, mesh refuses and writes nothing.
printf 'OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n' > "$work/open.off"
expect 1 "info on an open surface" -- "$tetfront" info "$work/open.off"
has out.txt "BoundaryEdge"
expect 1 "mesh refuses an open surface" -- "$tetfront" mesh "$work/open.off" -o "$work/open.mesh"
no_file "$work/open.mesh" "mesh of an open surface"
has err.txt "cannot be meshed"

# A malformed file: the error names the file and line; no output.
expect 1 "a truncated file" -- "$tetfront" mesh "$data/bad/off_short_vertex.off" -o "$work/bad.mesh"
has err.txt "off_short_vertex.off:4"
no_file "$work/bad.mesh" "mesh of a malformed file"

# A broken mesh fails the check: one tet inverted.
awk 'BEGIN{t=0} /^Tetrahedra/{t=1; print; getline; print; getline; split($0,a," "); print a[2], a[1], a[3], a[4], a[5]; next} {print}' "$work/cube.mesh" > "$work/inverted.mesh"
expect 1 "check an inverted tet" -- "$tetfront" check "$work/inverted.mesh" --surface "$data/good/cube.off"
has out.txt "INVALID"

# Unknown options, commands and output formats are errors.
expect 2 "an unknown command" -- "$tetfront" frobnicate
expect 1 "an unknown option" -- "$tetfront" info --frob "$data/good/cube.off"
expect 1 "an unknown output format" -- "$tetfront" mesh "$data/good/cube.off" -o "$work/cube.xyz"
no_file "$work/cube.xyz" "unknown output format"

echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
