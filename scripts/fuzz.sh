#!/usr/bin/env bash
# Runs the libFuzzer targets (see README "Robustness"), one after another, each for SECONDS,
# seeded with the corpus's files of its format (build/tests/run_corpus --write) and the bundled
# scenes and robot; leaks inside the libraries of scripts/sanitizers/lsan.supp (Coin's class data) are
# not findings. Findings (crash-*, leak-*, timeout-*, oom-*) land in OUT/TARGET/.
#   bash scripts/fuzz.sh [BUILD=build-fuzz] [SECONDS=600] [TARGET...]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build-fuzz}" && pwd)
EACH=${2:-600}
shift $(( $# > 2 ? 2 : $# ))
TARGETS=(${@:-fuzz_scene fuzz_urdf fuzz_bvh fuzz_recording fuzz_basis fuzz_path fuzz_sectors fuzz_glove fuzz_markers fuzz_kautham fuzz_kautham_controls fuzz_synergy_tree fuzz_inventor fuzz_mesh})
OUT=${FUZZ_OUT:-$BUILD/fuzz-runs}
CORPUS_TOOL=${CORPUS_TOOL:-$ROOT/build/tests/run_corpus}

mkdir -p "$OUT/files"
if [[ -x "$CORPUS_TOOL" ]]; then "$CORPUS_TOOL" --write "$OUT/files" "$ROOT" > /dev/null; fi

seed() {  # seed TARGET PATTERN... : files under 64 KiB matching the patterns
  local dir="$OUT/$1/seeds"; shift
  mkdir -p "$dir"
  for pattern in "$@"; do
    for f in $pattern; do
      [[ -f "$f" && $(stat -c %s "$f") -lt 65536 ]] && cp "$f" "$dir/" || true
    done
  done
}
seed fuzz_scene "$OUT/files/scene-*.yaml" "$OUT/files/mesh-*-scene.yaml" "$ROOT/scenes/*/scene.yaml"
seed fuzz_urdf "$OUT/files/robot-*.urdf" "$ROOT/scenes/robots/*.urdf"
seed fuzz_bvh "$OUT/files/motion-*.bvh"
seed fuzz_recording "$OUT/files/rec-*.csv"
seed fuzz_basis "$OUT/files/basis-*.json"
seed fuzz_path "$OUT/files/path-*.json" "$OUT/files/args-path.json"
seed fuzz_sectors "$OUT/files/sectors-*.json"
seed fuzz_glove "$OUT/files/glove-*.csv"
seed fuzz_markers "$OUT/files/markers-*.csv"
seed fuzz_kautham "$OUT/files/kautham-problem-*.xml" "$OUT/files/kautham-controls-*-problem.xml"
seed fuzz_kautham_controls "$OUT/files/kautham-controls-*.cntr"
seed fuzz_synergy_tree "$OUT/files/kautham-tree-*.xml"
seed fuzz_inventor "$OUT/files/kautham-model-*.iv" "$OUT/files/kautham-model-*.wrl"
# fuzz_mesh's inputs start with a byte that picks the format (0 STL, 1 OBJ, 2 COLLADA, 3 PLY)
mkdir -p "$OUT/fuzz_mesh/seeds"
for f in "$OUT"/files/mesh-*.stl "$OUT"/files/mesh-*.obj "$ROOT"/../shared/data/*/meshes/*.STL "$ROOT"/../shared/data/*/meshes/*/*.stl \
         "$ROOT"/../shared/data/*/meshes/*/*.dae; do
  [[ -f "$f" && $(stat -c %s "$f") -lt 65536 ]] || continue
  case "${f,,}" in *.stl) b='\x00' ;; *.obj) b='\x01' ;; *.dae) b='\x02' ;; *) continue ;; esac
  { printf "$b"; cat "$f"; } > "$OUT/fuzz_mesh/seeds/$(basename "$f")"
done

status=0
for target in "${TARGETS[@]}"; do
  dir="$OUT/$target"
  mkdir -p "$dir/corpus"
  echo "$target: ${EACH}s ..."
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$ROOT/scripts/sanitizers/lsan.supp} nice -n 15 "$BUILD/fuzz/$target" -max_total_time="$EACH" -timeout=20 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$dir/" "$dir/corpus" "$dir/seeds" \
      > "$dir/log.txt" 2>&1 || status=1
  findings=$(ls "$dir" | grep -cE '^(crash|leak|timeout|oom|slow-unit)-' || true)
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$dir/log.txt" | grep -oE '[0-9]+$' || echo "?")
  echo "$target: $runs inputs in ${EACH}s, $findings findings (log: $dir/log.txt)"
  [[ "$findings" == 0 ]] || status=1
done
exit $status
