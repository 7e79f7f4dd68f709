#!/bin/bash
# docs/parameters.md must be what teleop-params --markdown prints (the table in
# common/config/src/parameter_table.cpp is the one declaration of every config key).
# Usage: parameters_doc_test.sh TELEOP_PARAMS SOURCE_DIR
set -u
params="$1" root="$2"
if ! diff -u "$root/docs/parameters.md" <("$params" --markdown); then
  echo "docs/parameters.md is out of date; regenerate it with:" >&2
  echo "  build/bin/teleop-params --markdown > docs/parameters.md" >&2
  exit 1
fi
echo "docs/parameters.md is current"
