#!/usr/bin/env bash
# Fuzzes the readers of Phonoscope: builds the libFuzzer targets of fuzz/ with Clang
# (AddressSanitizer, UndefinedBehaviorSanitizer) in a build folder of their own, makes their
# seed corpora with the program itself, and runs each target for SECONDS (default 60).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     build, seed and run
#   scripts/fuzz.sh --prepare [TARGET...]     build and seed only
#   scripts/fuzz.sh --run-only SECONDS [TARGET...]
#
# Targets (default: all, one per fuzz/*.cpp): keys_json keys_csv fit tracks phones_tsv
# textgrid rhubarb_json visemes rig manifest_csv manifest_jsonl audio landmarks head_mesh
# character. The seeds come from
# the program (PHONOSCOPE, default build/phonoscope, built when missing): pose --keys-out
# and --rig-out, fit, sync and export, its viseme table, espeak-ng's speech through ffmpeg,
# rig (the default head rigged from its render, and rig --default);
# the formats it reads but never writes (phone TSV, TextGrid, manifests, landmarks, small
# meshes) get small examples
# written here. Everything goes into FUZZ_BUILD (default build-fuzz/): seeds/ (made afresh),
# corpus/ (kept between runs), findings/ (inputs that failed), logs/. Prints each target's
# executions; exits 1 when a target found a crash, a sanitizer report, a hang (-timeout)
# or memory past the limit (-rss_limit_mb), 77 (CTest's "skipped") without clang++.
# FUZZ_RUNS=N stops each target after N executions (SECONDS still bounds it).
set -euo pipefail

if ! command -v clang++ >/dev/null; then
  echo "fuzz.sh: clang++ not found, so the fuzz targets are not built or run (apt-get install clang)"
  exit 77  # "skipped" to CTest
fi

root=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD:-$root/build-fuzz}
program=${PHONOSCOPE:-$root/build/phonoscope}
mapfile -t all < <(cd "$root/fuzz" && ls *.cpp | grep -vx fuzz.cpp | sed 's/\.cpp$//')

step=all
case "${1:-}" in --prepare | --run-only) step=$1 && shift ;; esac
seconds=60
if [ "$step" != --prepare ] && [ $# -gt 0 ]; then seconds=$1 && shift; fi
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")

build_targets() {
  if [ ! -f "$build/CMakeCache.txt" ]; then
    CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DPHONOSCOPE_FUZZ=ON -DBUILD_TESTING=OFF \
      -DPHONOSCOPE_BENCH=OFF -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  cmake --build "$build" -j2 --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null
}

# The program, for the seeds.
program_ready() {
  if [ ! -x "$program" ]; then
    cmake -S "$root" -B "$root/build" >/dev/null && cmake --build "$root/build" -j2 --target phonoscope >/dev/null
  fi
}

# seed TARGET NAME: the file NAME in TARGET's seed folder (made, and said, on stdout).
seed() { mkdir -p "$build/seeds/$1" && echo "$build/seeds/$1/$2"; }

run() { "$program" --quiet --force "$@" >/dev/null; }

# A short spoken sound for the audio seeds and the syncs.
speech() {
  local wav="$build/seeds/speech.wav"
  [ -f "$wav" ] || { mkdir -p "$build/seeds" && espeak-ng -w "$wav" "bin blue"; }
  echo "$wav"
}

make_seeds() {
  local target=$1 k=$build/seeds/keys_json
  case $target in
    keys_json | keys_csv)
      local ext=json && [ "$target" = keys_csv ] && ext=csv
      run pose --set jaw=0.3 --set orbicularis_oris=0.2 --keys-out "$(seed "$target" open.$ext)"
      run pose --expression happy --keys-out "$(seed "$target" happy.$ext)"
      run pose --set risorius_l=0.6 --set zygomatic_major_r=0.4 --keys-out "$(seed "$target" wide.$ext)" ;;
    fit)
      make_seeds keys_json
      for key in "$k"/*.json; do run fit "$key" -o "$(seed fit "$(basename "$key")")"; done ;;
    tracks)
      make_seeds fit
      run sync "$(speech)" -o "$(seed tracks audio.json)"
      run sync "$(speech)" --fit "$build/seeds/fit/open.json" -o "$(seed tracks fitted.json)"
      run export "$(seed tracks audio.json)" --format json -o "$(seed tracks frames.json)" ;;
    rhubarb_json)
      make_seeds tracks
      run export "$build/seeds/tracks/audio.json" --format rhubarb-json -o "$(seed rhubarb_json cues.json)" ;;
    visemes) cp "$root/corpora/visemes.json" "$(seed visemes visemes.json)" ;;
    rig) run pose --rig-out "$(seed rig rig.json)" ;;
    audio)
      cp "$(speech)" "$(seed audio speech.wav)"
      for ext in flac ogg aiff; do
        ffmpeg -nostdin -v error -y -i "$(speech)" -t 0.3 -ar 8000 "$(seed audio short.$ext)"
      done
      { printf '\xff'; head -c 2000 "$(speech)"; } >"$(seed audio raw.pcm)" ;;
    phones_tsv)
      printf 'start\tend\tphone\tword\n0.00\t0.12\tB\tbin\n0.12\t0.25\tIH1\tbin\n0.25\t0.40\tN\tbin\n0.45\t0.6\tsil\n' \
        >"$(seed phones_tsv bin.tsv)" ;;
    textgrid)
      printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n\nxmin = 0\nxmax = 0.4\ntiers? <exists>\nsize = 2\nitem []:\n    item [1]:\n        class = "IntervalTier"\n        name = "phones"\n        xmin = 0\n        xmax = 0.4\n        intervals: size = 3\n        intervals [1]:\n            xmin = 0\n            xmax = 0.12\n            text = "B"\n        intervals [2]:\n            xmin = 0.12\n            xmax = 0.25\n            text = "IH1"\n        intervals [3]:\n            xmin = 0.25\n            xmax = 0.4\n            text = "N"\n    item [2]:\n        class = "IntervalTier"\n        name = "words"\n        xmin = 0\n        xmax = 0.4\n        intervals: size = 1\n        intervals [1]:\n            xmin = 0\n            xmax = 0.4\n            text = "bin"\n' \
        >"$(seed textgrid long.TextGrid)"
      printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n\n0\n0.4\n<exists>\n1\n"IntervalTier"\n"phones"\n0\n0.4\n2\n0\n0.2\n"M"\n0.2\n0.4\n"AA"\n' \
        >"$(seed textgrid short.TextGrid)" ;;
    landmarks)
      printf '{"landmarks":{"mouth_corner_l":[25,-40,80],"mouth_corner_r":[-25,-40,80],"upper_lip":[0,-33,88],"lower_lip":[0,-47,86],"nose_tip":[0,0,105],"chin":[0,-70,80]}}\n' \
        >"$(seed landmarks mouth.json)" ;;
    head_mesh)
      # The first byte picks the format (fuzz/head_mesh.cpp): 0 OBJ, 1 PLY (ASCII, binary), 3 glTF;
      # a tetrahedron in each.
      printf '\000v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' >"$(seed head_mesh tetra.obj)"
      printf '\001ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' \
        >"$(seed head_mesh tetra.ply)"
      printf '\001ply\012format binary_little_endian 1.0\012element vertex 4\012property float x\012property float y\012property float z\012element face 4\012property list uchar int vertex_indices\012end_header\012\000\000\000\000\000\000\000\000\000\000\000\000\000\000\200?\000\000\000\000\000\000\000\000\000\000\000\000\000\000\200?\000\000\000\000\000\000\000\000\000\000\000\000\000\000\200?\003\000\000\000\000\002\000\000\000\001\000\000\000\003\000\000\000\000\001\000\000\000\003\000\000\000\003\000\000\000\000\003\000\000\000\002\000\000\000\003\001\000\000\000\002\000\000\000\003\000\000\000' >"$(seed head_mesh tetra-binary.ply)"
      printf '\003%s\n' '{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],"buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAACAAEAAAABAAMAAAADAAIAAQACAAMA"}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24}],"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},{"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}]}' >"$(seed head_mesh tetra.gltf)" ;;
    character)
      # Rigged from the default head at rest, which the target writes beside each input as head.obj.
      local dir
      dir=$(dirname "$(seed character default.json)")
      run rig --default -o "$dir/default.json"
      (cd "$dir" && run pose -o head.obj && run rig head.obj -o rigged.json && rm -f head.obj head.mtl) ;;
    manifest_csv)
      printf 'id,audio,transcript,video,view,size,fps,silent,caption,speed\none,clips/a.wav,bin blue,,front,320x240,25,false,"say ""bin""",1\n,clips/a.wav,clips/a.txt,clips/a.mpg,side,,30,true,,0.5\n' \
        >"$(seed manifest_csv rows.csv)" ;;
    manifest_jsonl)
      printf '{"id":"one","audio":"clips/a.wav","transcript":"bin blue","view":"mouth","fps":24,"silent":true}\n{"audio":"clips/link.wav","video":"clips/a.mpg","caption":null,"speed":2}\n' \
        >"$(seed manifest_jsonl rows.jsonl)" ;;
  esac
}

# The targets' temporary files in memory when /dev/shm is there; ASan without the filling of
# new memory and with a smaller quarantine (2-3x the executions for the readers that take
# files and allocate much).
[ -w /dev/shm ] && export TMPDIR=${TMPDIR:-/dev/shm}
export ASAN_OPTIONS=${ASAN_OPTIONS:-max_malloc_fill_size=0:quarantine_size_mb=16}

# fuzz TARGET: runs it for $seconds on its corpus and seeds; prints its executions.
fuzz() {
  local target=$1 log=$build/logs/$1.log
  mkdir -p "$build/corpus/$target" "$build/findings" "$build/logs"
  local status=0 runs_limit=()
  [ -n "${FUZZ_RUNS:-}" ] && runs_limit=(-runs="$FUZZ_RUNS")
  LSAN_OPTIONS=suppressions=$root/fuzz/lsan.supp "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$build/findings/$target-" "${runs_limit[@]}" \
    "$build/corpus/$target" "$build/seeds/$target" >"$log" 2>&1 || status=$?
  local runs took
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  if [ $status -ne 0 ]; then
    echo "$target: FAILED after ${runs:-?} executions (log: $log)"
    grep -m 3 -E "ERROR|SUMMARY|==[0-9]+==|deadly signal|timeout" "$log" || true
    return 1
  fi
  echo "$target: ${runs:-?} executions in ${took:-$seconds} s, no crash, hang or out-of-memory"
}

if [ "$step" != --run-only ]; then
  build_targets
  program_ready
  rm -rf "$build/seeds"
  for target in "${targets[@]}"; do make_seeds "$target"; done
fi
[ "$step" = --prepare ] && exit 0
failed=0
for target in "${targets[@]}"; do fuzz "$target" || failed=1; done
exit $failed
