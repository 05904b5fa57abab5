#!/usr/bin/env bash
# Runs one libFuzzer target for a given time:  tests/fuzz/run.sh TARGET SECONDS [extra libFuzzer flags]
#   TARGET: pddl | scene | urdf | mesh | plan  (see tests/fuzz/README.md)
# Builds nothing: configure and build once with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#     -DATTACHE_FUZZ=ON -DATTACHE_BUILD_GUI=OFF -DATTACHE_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target fuzz_TARGET
# The committed seed corpus (tests/fuzz/corpus/TARGET) is only read; new inputs go to
# $BUILD/fuzz-work/TARGET and crashes/timeouts/leaks to $BUILD/fuzz-artifacts/TARGET.
# Exit code: libFuzzer's (0 = no finding in the given time).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
target="${1:?usage: run.sh TARGET SECONDS [libFuzzer flags]}"
seconds="${2:?usage: run.sh TARGET SECONDS [libFuzzer flags]}"
shift 2
build="${ATTACHE_FUZZ_BUILD:-$root/build-fuzz}"
exe="$build/tests/fuzz/fuzz_$target"
[[ -x "$exe" ]] || { echo "run.sh: $exe not built (see the header of this script)" >&2; exit 66; }
work="$build/fuzz-work/$target"
artifacts="$build/fuzz-artifacts/$target"
mkdir -p "$work" "$artifacts"
dict=()
[[ -f "$here/dict/$target.dict" ]] && dict=("-dict=$here/dict/$target.dict")
# A hang is any input that takes more than 1 s (wall clock; ATTACHE_FUZZ_TIMEOUT overrides it
# on a machine so loaded that wall time says little) and every input slower than 1 s is logged
# ("Slowest unit"); 2 GiB RSS is far above what any seed needs.
timeout="${ATTACHE_FUZZ_TIMEOUT:-1}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
exec "$exe" "$work" "$here/corpus/$target" \
  -max_total_time="$seconds" -timeout="$timeout" -report_slow_units=1 -rss_limit_mb=2048 -max_len=65536 \
  -artifact_prefix="$artifacts/" -print_final_stats=1 "${dict[@]}" "$@"
