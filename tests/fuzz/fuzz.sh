#!/usr/bin/env bash
# The label fuzz (tests/fuzz/CMakeLists.txt) runs this; it also runs by hand.
#   fuzz.sh build SOURCE_DIR FUZZ_BUILD_DIR
#     configure FUZZ_BUILD_DIR with clang++-14 and TAMARIN_FUZZ=ON, build the fuzz targets only
#   fuzz.sh run SOURCE_DIR FUZZ_BUILD_DIR TARGET [SECONDS]
#     fuzz TARGET for SECONDS (default $TAMARIN_FUZZ_SECONDS, else 25) from the seed corpus
#     tests/fuzz/corpus/TARGET; what it finds new is kept in FUZZ_BUILD_DIR/corpus/TARGET for
#     the next run. Fails on a crash, leak, timeout (10 s one input) or OOM (2 GiB), leaving the
#     input in FUZZ_BUILD_DIR/artifacts/ and the command that replays it in the log.
set -euo pipefail
mode=$1 source_dir=$2 build_dir=$3

case $mode in
build)
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Warnings are the g++ build's gate (TAMARIN_WERROR there); this build only fuzzes.
  CC=clang-14 CXX=clang++-14 cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTAMARIN_FUZZ=ON -DTAMARIN_BUILD_TESTS=OFF -DTAMARIN_WERROR=OFF "${launcher[@]}" >/dev/null
  start=$SECONDS
  cmake --build "$build_dir" -j "$(nproc)" --target tamarin_fuzz_targets
  echo "tamarin: fuzz targets built in $((SECONDS - start)) s"
  ;;
run)
  target=$4 seconds=${5:-${TAMARIN_FUZZ_SECONDS:-25}}
  seeds=$source_dir/tests/fuzz/corpus/$target
  corpus=$build_dir/corpus/$target
  artifacts=$build_dir/artifacts
  mkdir -p "$corpus" "$artifacts"
  [ -d "$seeds" ] || { echo "fuzz.sh: error: no seed corpus at $seeds" >&2; exit 2; }
  # The targets that read files write their input here: tmpfs when there is one.
  scratch_parent=/dev/shm
  [ -d "$scratch_parent" ] && [ -w "$scratch_parent" ] || scratch_parent=${TMPDIR:-/tmp}
  scratch=$(mktemp -d "$scratch_parent/tamarin-fuzz-$target.XXXXXX")
  trap 'rm -rf "$scratch"' EXIT
  # New inputs go to the first folder only: the committed seeds are read, never written.
  TAMARIN_FUZZ_SCRATCH=$scratch "$build_dir/tests/fuzz/targets/$target" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/$target-" "$corpus" "$seeds"
  ;;
*)
  echo "fuzz.sh: error: unknown mode '$mode'; expected build or run" >&2
  exit 2
  ;;
esac
