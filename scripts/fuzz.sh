#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan, Vulkan-free, in build-fuzz/) and runs each for
# a bounded time: scripts/fuzz.sh [SECONDS_PER_TARGET (default 60)] [TARGET...]
# Corpus: the project-made seeds (isd_make_fuzz_seeds) plus the shared assets' small scenes and
# envmaps, then whatever the runs add (kept in build-fuzz/corpus/ between runs). A crash, leak,
# timeout or sanitizer report fails the script; libFuzzer writes the input to
# build-fuzz/artifacts/<target>/, which belongs in tests/fuzz/regressions/<target>/ once fixed.
source "$(dirname "$0")/common.sh"
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(gltf glb exr hdr sh_coeffs table_cache); fi

install_missing_packages
build_dir="$isd_root/build-fuzz"
if [ ! -f "$build_dir/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S "$isd_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DISD_FUZZ=ON -DISD_WITH_VULKAN=OFF
fi
cmake --build "$build_dir" -j "$(nproc)" --target isd_make_fuzz_seeds $(printf 'fuzz_%s ' "${targets[@]}")

# Seeds are rebuilt every run (cheap); inputs larger than max_len would only slow mutation down.
max_len=131072
rm -rf "$build_dir/seeds"
"$build_dir/tests/fuzz/isd_make_fuzz_seeds" "$build_dir/seeds"
shared="$isd_root/../shared/assets"
add_shared() {  # target, find expression...
  local target="$1"; shift
  [ -d "$shared" ] || return 0
  find "$shared" -type f "$@" -size -"$max_len"c -exec cp {} "$build_dir/seeds/$target/" \;
}
add_shared gltf -name '*.gltf'
add_shared glb -name '*.glb'
add_shared exr -name '*.exr'
add_shared hdr -name '*.hdr'
[ -d "$shared" ] || echo "fuzz: $shared is absent; using the project-made seeds only"

# Leaks are checked (LeakSanitizer at exit of each input's process and in libFuzzer's -detect_leaks);
# UB aborts (-fno-sanitize-recover). rss_limit leaves room for the largest map the documented
# limits allow (2^27 texels as float RGB, 1.5 GiB).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
summary="$build_dir/fuzz_summary.txt"
: > "$summary"
status=0
for target in "${targets[@]}"; do
  mkdir -p "$build_dir/corpus/$target" "$build_dir/artifacts/$target"
  log="$build_dir/fuzz_$target.log"
  if ! nice -n 10 "$build_dir/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=4096 -max_len="$max_len" -print_final_stats=1 \
      -artifact_prefix="$build_dir/artifacts/$target/" \
      "$build_dir/corpus/$target" "$build_dir/seeds/$target" > "$log" 2>&1; then
    echo "fuzz_$target FAILED (see $log; input in $build_dir/artifacts/$target/)"
    tail -n 40 "$log"
    status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz_$target: $runs executions in ${seconds}s" | tee -a "$summary"
done
exit $status
