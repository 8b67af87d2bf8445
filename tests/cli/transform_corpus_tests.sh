#!/usr/bin/env bash
# scripts/transform-corpus on a corpus of three models: a built-in box (OFF), the same box as
# COFF with colours, an STL sphere (read with meshio), and one model the manifest calls invalid.
# Each transform keeps the faces and moves every vertex as it says (checked in Python against
# the source: rotation lengths kept, translation, scale); the manifest lists the valid three;
# `tetfront info` accepts the rotated box and `tetfront mesh` meshes it; an unknown transform
# and a missing corpus exit 2. usage: transform_corpus_tests.sh TETFRONT REPO WORK_DIR (needs
# Debian's python3-meshio, which scripts/install-deps installs: it fails without, not skipped)
set -u
tetfront=$1 repo=$2 work=$3
script="$repo/scripts/transform-corpus" python=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work/src/models/a"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
"$tetfront" surface box --n 2 -o "$work/src/models/a/box.off" -q || { echo "FAIL: tetfront surface box"; exit 1; }
"$tetfront" surface sphere --level 1 -o "$work/src/models/a/ball.stl" -q || { echo "FAIL: tetfront surface sphere"; exit 1; }
# The box as COFF: four colour numbers after each vertex.
awk 'NR == 1 { print "COFF"; next } NR == 2 { split($0, c); nv = c[1]; print; next }
     NR - 2 <= nv { print $0 " 192 192 192 255"; next } { print }' "$work/src/models/a/box.off" >"$work/src/models/a/cbox.off"
cp "$work/src/models/a/box.off" "$work/src/models/a/bad.off"
printf 'path\tpackage\tn_vertices\tn_triangles\tvalid\treason\n' >"$work/src/manifest.tsv"
for m in box cbox; do printf 'models/a/%s.off\tp\t26\t48\tyes\t\n' "$m" >>"$work/src/manifest.tsv"; done
printf 'models/a/ball.stl\tp\t42\t80\tyes\t\n' >>"$work/src/manifest.tsv"
printf 'models/a/bad.off\tp\t26\t48\tno\tsomething\n' >>"$work/src/manifest.tsv"

for t in rotate translate shrink grow; do
  dst="$work/$t"
  "$script" --transform "$t" "$work/src" "$dst" >"$work/out.txt" 2>&1 || { fail "$t: exit $?"; sed 's/^/  | /' "$work/out.txt"; continue; }
  [ "$(tail -n +2 "$dst/manifest.tsv" | cut -f1 | paste -sd' ')" = "models/a/box.off.off models/a/cbox.off.off models/a/ball.stl.off" ] ||
    fail "$t: manifest lists $(tail -n +2 "$dst/manifest.tsv" | cut -f1 | paste -sd' ')"
  [ -e "$dst/models/a/bad.off.off" ] && fail "$t: the invalid model was written"
  "$python" - "$t" "$work/src/models/a/box.off" "$dst/models/a/box.off.off" "$dst/models/a/cbox.off.off" <<'PY' || fail "$t: vertices or faces not as the transform says"
import math, sys
t, src, dst, cdst = sys.argv[1:]
def read(p):
    lines = [l.split() for l in open(p) if l.strip()]
    nv, nf = int(lines[1][0]), int(lines[1][1])
    return [tuple(map(float, l[:3])) for l in lines[2:2 + nv]], [l for l in lines[2 + nv:2 + nv + nf]]
(p, f), (q, g), (r, h) = read(src), read(dst), read(cdst)
assert f == g == h and len(p) == len(q) == len(r) and q == r, "faces or counts differ"
d = lambda a, b: math.dist(a, b)
for i in range(len(p)):
    for j in range(i + 1, len(p)):
        if t == "rotate": assert abs(d(q[i], q[j]) - d(p[i], p[j])) < 1e-12
        if t == "shrink": assert abs(d(q[i], q[j]) - 1e-6 * d(p[i], p[j])) < 1e-18
        if t == "grow": assert abs(d(q[i], q[j]) - 1e6 * d(p[i], p[j])) < 1e-6
if t == "rotate": assert max(abs(a - b) for x, y in zip(p, q) for a, b in zip(x, y)) > 0.1
if t == "translate": assert all(abs(y[0] - x[0] - 1e6) < 1e-9 and abs(y[1] - x[1] + 2e6) < 1e-9 and abs(y[2] - x[2] - 3e5) < 1e-9 for x, y in zip(p, q))
PY
done
"$tetfront" info "$work/rotate/models/a/box.off.off" >"$work/info.txt" 2>&1 || fail "tetfront info rejects the rotated box"
"$tetfront" mesh "$work/rotate/models/a/ball.stl.off" -o "$work/ball.vtu" -q || fail "tetfront mesh on the rotated sphere"
got=0; "$script" --transform spin "$work/src" "$work/x" >/dev/null 2>&1 || got=$?
[ "$got" -eq 2 ] || fail "an unknown transform exits $got, not 2"
got=0; "$script" "$work/nothing" "$work/y" >/dev/null 2>&1 || got=$?
[ "$got" -eq 2 ] || fail "a missing corpus exits $got, not 2"
[ "$failures" -eq 0 ] && echo "transform-corpus: all checks passed"
exit $((failures > 0))
