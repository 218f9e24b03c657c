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
# The synthetic head cut off inside its vertex list, mid-line.
head -c $(( $(stat -c %s "$head") * 2 / 5 )) "$head" > "$dir/truncated.obj"
