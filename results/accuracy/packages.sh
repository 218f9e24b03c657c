# Sourced by results/accuracy/run.sh and sweep_run.sh (after run_common.sh):
# the three packages their scenes name, made when missing.
[ -f build/demo/package/head.glb ] || "$bin/scalp_tools" preprocess --input build/assets/synthetic_head.obj --out build/demo/package > /dev/null
[ -f build/table1/package/head.glb ] || "$bin/scalp_tools" preprocess --scalp-triangles 104 --out build/table1/package > /dev/null
[ -f build/lod/scan_package/head.glb ] || "$bin/scalp_tools" preprocess --input "$scan" --roots 100000 --out build/lod/scan_package > /dev/null
