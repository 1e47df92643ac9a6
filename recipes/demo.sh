#!/usr/bin/env bash
# Short demo of the feature-file tools: a 33-dim USER file (the golden
# corpus file from tests/golden if present, else a CSV capture made
# here and imported with HCopy) is converted to USER_D_A with a CRC, listed
# with HList, and copied back to plain USER, which must equal the source.
# Run from anywhere; everything is written to a temporary directory.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${GHTK_BIN:-$root/build/bin}
golden=${GHTK_GOLDEN:-$root/tests/golden/grasp}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for t in HCopy HList; do
  [ -x "$bin/$t" ] || { echo "demo: $bin/$t not built (run ./run build)" >&2; exit 1; }
done

src=$golden/corpus/data/u1_train_005.usr
if [ ! -f "$src" ]; then
  # 100 frames of 16 joint angles and 16 pressures; feature 33 = max pressure.
  awk 'BEGIN { for (t = 0; t < 100; t++) { line = "";
         for (j = 0; j < 32; j++) line = line (j ? "," : "") sprintf("%.4f", (j < 16 ? 0.5 : 0.01) * (1 + sin(0.05 * t * (j + 1))));
         print line } }' > "$tmp/capture.csv"
  printf 'SOURCEFORMAT = CSV\nCSVCOLUMNS = "0-15 16-31 max(16-31)"\nSAVEWITHCRC = F\n' > "$tmp/csv.cfg"
  "$bin/HCopy" -C "$tmp/csv.cfg" "$tmp/capture.csv" "$tmp/source.usr"
  src=$tmp/source.usr
fi
echo "== source: $src"

printf 'TARGETKIND = USER_D_A\nSAVEWITHCRC = T\n' > "$tmp/da.cfg"
"$bin/HCopy" -T 1 -C "$tmp/da.cfg" "$src" "$tmp/demo.da.usr"
"$bin/HList" -h -e 1 "$tmp/demo.da.usr"

printf 'TARGETKIND = USER\nSAVEWITHCRC = F\n' > "$tmp/back.cfg"
"$bin/HCopy" -C "$tmp/back.cfg" "$tmp/demo.da.usr" "$tmp/demo.back.usr"
if cmp -s "$src" "$tmp/demo.back.usr"; then
  echo "== copied back to USER: identical to the source"
else
  echo "== copied back to USER: differs from the source" >&2
  exit 1
fi
