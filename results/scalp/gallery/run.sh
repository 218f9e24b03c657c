#!/usr/bin/env bash
# results/scalp/gallery: every head we have, as given and as other tools would
# export it (turned by a seeded random rotation, in another unit, with a
# character generator's helper geometry), preprocessed with no flags through
# scalp_tools batch. Run from anywhere after `make build`; about a minute here.
set -euo pipefail
cd "$(dirname "$0")/../../.."
scalp=build/bin/scalp_tools
assets=${HAIRLOD_ASSETS:-../shared/assets}
work=build/gallery
rm -rf "$work" && mkdir -p "$work/heads"
ln -s "$(realpath "$assets/heads/lee_perry_smith.obj")" "$work/heads/scan.obj"
ln -s /usr/share/assimp/models/Collada/human.zae "$work/heads/human.zae"
ln -s "$(realpath build/assets/synthetic_head.obj)" "$work/heads/synthetic.obj"
ln -s "$(realpath "$assets/grooms/Bangs_head.ply")" "$work/heads/bangs.ply"
for head in scan.obj human.zae synthetic.obj bangs.ply; do
  name=${head%.*}
  "$scalp" variant "$work/heads/$head" --turn-seed 1 --unit mm --out "$work/heads/${name}_turned1_mm.obj"
  "$scalp" variant "$work/heads/$head" --turn-seed 2 --unit in --out "$work/heads/${name}_turned2_in.obj"
  "$scalp" variant "$work/heads/$head" --helpers --turn-seed 3 --unit cm --out "$work/heads/${name}_helpers_turned3_cm.obj"
done
set +e
(cd "$work" && ../bin/scalp_tools batch heads --out out --roots 20000)
status=$?
set -e
cp "$work/out/summary.csv" "$work/out/contact_sheet.png" results/scalp/gallery/
echo "gallery: batch exit status $status; results/scalp/gallery/summary.csv and contact_sheet.png"
