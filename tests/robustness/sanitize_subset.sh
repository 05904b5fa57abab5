#!/usr/bin/env bash
# CI's sanitizer job: the readers of untrusted input and their tests, built with
# -DATTACHE_SANITIZE=ON (ASan + UBSan, -fno-sanitize-recover) and run. The whole suite under the
# sanitizers takes hours on the 2-core CI machine (docs/robustness.md, "Sanitizers").
#   tests/robustness/sanitize_subset.sh     BUILD_DIR (default build-sanitize), JOBS,
#                                           ATTACHE_SANITIZE_SYMBOLIC=1 (or the older name
#                                           ATTACHE_SANITIZE_ALL_CORE=1): also the symbolic
#                                           library and the tests on it (fuzz regressions,
#                                           open list, search bounds; ~15 min more)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build_dir="${BUILD_DIR:-build-sanitize}"
jobs="${JOBS:-$(nproc)}"
# The readers of untrusted files (mesh, PLY, URDF inside the scene loader, scenes), output
# files, and the rest of attache_core (the meshes they build, robot model, kinematics): core
# only, so the job stays within CI's budget (~10 min on 2 cores; docs/robustness.md, "CI").
targets=(test_core_mesh_io test_core_scene_loader test_robustness_ply_check
         test_robustness_output_file test_core_mesh test_core_primitives test_core_robot_model
         test_core_kinematics test_core_inverse_kinematics)
if [[ "${ATTACHE_SANITIZE_SYMBOLIC:-${ATTACHE_SANITIZE_ALL_CORE:-0}}" == 1 ]]; then
  targets+=(test_fuzz_regressions test_robustness_open_list test_robustness_search_bounds)
fi
mkdir -p "$build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DATTACHE_SANITIZE=ON \
  -DATTACHE_BUILD_GUI=OFF -DATTACHE_BUILD_BENCH=OFF > "$build_dir/configure.log" 2>&1 ||
  { cat "$build_dir/configure.log"; exit 1; }
cmake --build "$build_dir" -j "$jobs" --target "${targets[@]}"
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Each executable on its own (CTest would also list the suite's tests this job does not build).
failed=()
for t in "${targets[@]}"; do
  exe="$(find "$build_dir/tests" -type f -name "$t" -perm -u+x | head -n 1)"
  echo "== $t"
  if ! (cd "$(dirname "$exe")" && "./$t" --gtest_brief=1); then failed+=("$t"); fi
done
if ((${#failed[@]})); then
  echo "sanitizer subset: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "sanitizer subset: ${#targets[@]} test executables passed under ASan + UBSan"
