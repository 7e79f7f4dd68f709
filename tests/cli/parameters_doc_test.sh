#!/bin/bash
# docs/parameters.md and config/parameters.json must be what teleop-params --markdown and --json
# print (the table in common/config/src/parameter_table.cpp is the one declaration of every config
# key; the report and the benchmarks read defaults from config/parameters.json).
# Usage: parameters_doc_test.sh TELEOP_PARAMS SOURCE_DIR
set -u
params="$1" root="$2"
fail=0
if ! diff -u "$root/docs/parameters.md" <("$params" --markdown); then
  echo "docs/parameters.md is out of date; regenerate it with:" >&2
  echo "  build/bin/teleop-params --markdown > docs/parameters.md" >&2
  fail=1
fi
if ! diff -u "$root/config/parameters.json" <("$params" --json); then
  echo "config/parameters.json is out of date; regenerate it with:" >&2
  echo "  build/bin/teleop-params --json > config/parameters.json" >&2
  fail=1
fi
"$params" >/dev/null 2>&1
[[ $? -eq 2 ]] || { echo "teleop-params without --markdown or --json must exit 2" >&2; fail=1; }
((fail)) || echo "docs/parameters.md and config/parameters.json are current"
exit $fail
