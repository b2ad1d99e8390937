#!/bin/bash
# Peak resident memory of convert / run / eval / render on generated airborne tiles (README "Large tiles").
#   tests/bench/big_cloud_rss.sh BUILD_DIR WORK_DIR MILLIONS…     e.g. … build /tmp/tiles 1 5 20
# Prints one Markdown row per command and size: peak RSS (MB), bytes per point, wall seconds.
set -euo pipefail
build=$1 work=$2
shift 2
cli="$build/bin/lidarbench-cli"
gen="$build/bench/bench_big_cloud"
export QT_QPA_PLATFORM=offscreen
unset DISPLAY WAYLAND_DISPLAY
measure() {  # name points command…
  local name=$1 points=$2
  shift 2
  local log="$work/time.log"
  if ! /usr/bin/time -v "$@" >"$work/out.log" 2>"$log"; then
    echo "| $name | $((points / 1000000)) M | failed: $(grep -v '^\s' "$log" | tail -1) |"
    return
  fi
  local kb wall
  kb=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$log")
  wall=$(awk '/Elapsed \(wall clock\)/ {print $NF}' "$log")
  awk -v n="$name" -v p="$points" -v kb="$kb" -v w="$wall" \
    'BEGIN { printf "| %s | %d M | %.0f MB | %.1f B | %s |\n", n, p / 1e6, kb / 1024, kb * 1024 / p, w }'
}
echo "| command | points | peak RSS | per point | wall (m:s) |"
echo "|---|---|---|---|---|"
for m in "$@"; do
  points=$((m * 1000000))
  dir="$work/tile_${m}M"
  [ -f "$dir/cloud.bin" ] || "$gen" "$points" "$dir" >/dev/null
  rm -rf "$dir/out.las" "$dir/run" "$dir/out.png"
  measure "convert bin → las" "$points" "$cli" convert "$dir/cloud.bin" "$dir/out.las"
  measure "run ground.gpf" "$points" "$cli" run ground.gpf "$dir/cloud.bin" --out "$dir/run"
  measure "eval ground.gpf" "$points" "$cli" eval ground.gpf "$dir/cloud.bin" --labels "$dir/truth"
  measure "render (offscreen)" "$points" "$cli" render "$dir/cloud.bin" --out "$dir/out.png"
done
