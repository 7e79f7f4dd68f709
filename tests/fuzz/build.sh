#!/usr/bin/env bash
# Configures and builds the libFuzzer harnesses with clang-14 in their own build tree (every
# library instrumented with ASan, UBSan and coverage). Exits 77 (ctest: skipped) when clang-14 or
# its libFuzzer runtime is missing.
# Usage: tests/fuzz/build.sh SOURCE_DIR FUZZ_BUILD_DIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/fuzz_common.sh"
fuzz_dirs "   (builds tests/fuzz harnesses with clang-14; 77 = no clang-14)" 2 "$@"
if ! command -v clang++-14 >/dev/null || ! compgen -G "/usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null; then
  echo "SKIPPED: clang-14 with libFuzzer (packages clang-14 libclang-rt-14-dev) is not installed"
  exit 77
fi
cmake -S "$source_dir" -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTELEOP_FUZZ=ON -DTELEOP_BUILD_TESTS=OFF >"$build_dir.configure.log" 2>&1 ||
  { cat "$build_dir.configure.log"; exit 1; }
cmake --build "$build_dir" -j "$(nproc 2>/dev/null || echo 2)" --target fuzz_harnesses
