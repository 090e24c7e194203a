#!/usr/bin/env bash
# Applies .clang-format to every C++ source of the repository, or with
# --check fails listing the files that differ from it (run by scripts/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.cxx' '*.h')
if [ "${1:-}" = "--check" ]; then
  bad=$(clang-format --dry-run "${files[@]}" 2>&1 | grep -oE '^[^:]+:[0-9]+:[0-9]+: warning' | cut -d: -f1 | sort -u || true)
  if [ -n "$bad" ]; then
    echo "not formatted (run scripts/format.sh):"
    echo "$bad"
    exit 1
  fi
  echo "format: ${#files[@]} files match .clang-format"
else
  clang-format -i "${files[@]}"
fi
