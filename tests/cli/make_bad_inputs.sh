#!/usr/bin/env bash
# make_bad_inputs.sh DIR SYNTHETIC_HEAD_OBJ: writes the bad inputs the CLI tests feed to inspect.
set -eu
dir=$1 head=$2
rm -rf "$dir" && mkdir -p "$dir"
: > "$dir/empty.stl"
echo "not a mesh" > "$dir/unknown.xyz"
printf 'v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n' > "$dir/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n' > "$dir/inf.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' > "$dir/point_cloud.obj"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n' > "$dir/point_cloud.ply"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 99999999999\nproperty float x\nproperty float y\nproperty float z\nelement face 10\nproperty list uchar int vertex_indices\nend_header\n' > "$dir/hostile.ply"
# CCD benchmark query files: one outside the benchmark's layout, one with a broken row.
mkdir -p "$dir/ccd/loose" "$dir/ccd_row/edge-edge"
printf '1,1,0,1,0,1,0\n' > "$dir/ccd/loose/data.csv"
printf '1,1,0,1,0,1,0\n1,1,0,x,0,1,0\n' > "$dir/ccd_row/edge-edge/data.csv"
# The synthetic head cut off inside its vertex list, mid-line.
head -c $(( $(stat -c %s "$head") * 2 / 5 )) "$head" > "$dir/truncated.obj"

# Heads with no plausible scalp.
printf 'v 0 0 0\nv 0.15 0 0\nv 0 0.15 0\nv 0.15 0.15 0\nv 0 0 0.15\nv 0.15 0 0.15\nv 0 0.15 0.15\nv 0.15 0.15 0.15\n' > "$dir/cube.obj"
printf 'f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\nf 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n' >> "$dir/cube.obj"
printf 'v -0.1 0 -0.1\nv 0.1 0 -0.1\nv 0.1 0 0.1\nv -0.1 0 0.1\nf 1 3 2\nf 1 4 3\n' > "$dir/flat_plane.obj"
# A sphere of 10 m diameter (UV sphere, 24 x 12).
awk 'BEGIN { pi = atan2(0, -1); R = 5; n = 24; m = 12;
  print "v 0 " R " 0"; for (i = 1; i < m; i++) for (j = 0; j < n; j++) {
    t = pi * i / m; p = 2 * pi * j / n; printf "v %f %f %f\n", R * sin(t) * cos(p), R * cos(t), R * sin(t) * sin(p) }
  print "v 0 " (-R) " 0"; last = 2 + (m - 1) * n;
  for (j = 0; j < n; j++) printf "f 1 %d %d\n", 2 + (j + 1) % n, 2 + j;
  for (i = 0; i < m - 2; i++) for (j = 0; j < n; j++) { a = 2 + i * n + j; b = 2 + i * n + (j + 1) % n; c = a + n; d = b + n;
    printf "f %d %d %d\nf %d %d %d\n", a, b, d, a, d, c }
  for (j = 0; j < n; j++) printf "f %d %d %d\n", last, 2 + (m - 2) * n + j, 2 + (m - 2) * n + (j + 1) % n }' > "$dir/sphere_10m.obj"
# The synthetic head with a hole at the crown (every face on its top vertex removed) ...
top=$(awk '/^v / { n++; if (n == 1 || $3 > best) { best = $3; top = n } } END { print top }' "$head")
awk -v t="$top" '/^f / { split($2, a, "/"); split($3, b, "/"); split($4, c, "/"); if (a[1] == t || b[1] == t || c[1] == t) next } { print }' "$head" > "$dir/open_head.obj"
# ... and with a fin: a third face on an edge at the crown.
nv=$(grep -c '^v ' "$head")
nb=$(awk -v t="$top" '/^f / { split($2, a, "/"); split($3, b, "/"); split($4, c, "/"); if (a[1] == t) { print b[1]; exit } if (b[1] == t) { print c[1]; exit } if (c[1] == t) { print a[1]; exit } }' "$head")
{ cat "$head"; echo "v 0.001 0.1105 0.001"; echo "f $top $nb $((nv + 1))"; } > "$dir/nonmanifold_head.obj"
# Masks: not an image, and an image too small to paint a scalp on.
echo "not an image" > "$dir/mask_not_image.png"
printf 'P5\n4 4\n255\n' > "$dir/mask_4x4.pgm" && head -c 16 /dev/zero | tr '\0' '\377' >> "$dir/mask_4x4.pgm"

# A batch: the synthetic head beside a sphere (no orientation) and a missing file.
mkdir -p "$dir/batch"
cp "$head" "$dir/batch/head.obj"
printf '# two heads and a missing file\nhead.obj\n\n../sphere_10m.obj\nmissing.obj\n' > "$dir/batch/heads.txt"
