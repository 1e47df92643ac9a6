#!/usr/bin/env bash
# ./run fuzz [SECONDS] [NAME...]: every libFuzzer target of build-fuzz/fuzz
# (or the NAMEs given) for SECONDS each (default 60), under ASan+UBSan.
# Each target's corpus starts from its seeds (fuzz/seeds/NAME.txt) and its
# regressions and grows in build-fuzz/corpus/NAME; a crash, hang or leak
# is written to build-fuzz/findings/NAME/ and the run exits 1. Move a
# finding into fuzz/regressions/NAME/ once fixed: the tests replay it.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$repo/build-fuzz
seconds=${1:-60}
shift || true
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$repo"/fuzz/*_fuzz.cpp; do n=$(basename "$f" _fuzz.cpp); names+=("$n"); done
fi

status=0
for name in "${names[@]}"; do
  corpus=$build/corpus/$name findings=$build/findings/$name
  mkdir -p "$corpus" "$findings"
  # Seed files are copied in: libFuzzer fuzzes directories, not file lists.
  (cd "$repo" && while IFS= read -r pattern; do
     for p in $pattern; do
       if [ -d "$p" ]; then cp -r "$p"/. "$corpus"/; elif [ -f "$p" ]; then cp "$p" "$corpus"/; fi
     done
   done < "fuzz/seeds/$name.txt")
  [ -d "$repo/fuzz/regressions/$name" ] && cp -r "$repo/fuzz/regressions/$name"/. "$corpus"/
  echo "== $name: $(ls "$corpus" | wc -l) inputs, ${seconds}s"
  if ! "$build/fuzz/${name}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" 2>"$build/$name.log"; then
    echo "   FINDING: $(ls "$findings")   (log: $build/$name.log)"
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build/$name.log" | tr '\n' ' '
  echo
done
exit $status
