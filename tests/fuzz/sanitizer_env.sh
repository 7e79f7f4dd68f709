# Sourced by run_short.sh and run_long.sh: every sanitizer report ends the run as a crash;
# known_issues.supp lists UBSan reports to suppress (README.md, "Issues found"; none today).
fuzz_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:suppressions=$fuzz_dir/known_issues.supp}"
