#!/usr/bin/env bash
# Checks that every tracked C++ file is clang-format clean (.clang-format,
# Debian 12's clang-format 14). Fix with:  scripts/check-format.sh --fix
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} file(s) are not clang-format clean:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "check-format: run 'scripts/check-format.sh --fix'" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files clean"
