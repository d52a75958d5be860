#!/usr/bin/env bash
# The program records the commit of the tree it was built from (read at build time by
# cmake/git_commit.cmake, not at configure time): right after a build it equals the
# checkout's HEAD, with "-dirty" exactly when tracked source files differ from it.
#   check_version_commit.sh <saltation binary> <source dir>
set -euo pipefail
bin=$1
src=$2
git -C "$src" rev-parse HEAD > /dev/null 2>&1 || { echo "not a git checkout: skipped"; exit 77; }
want=$(git -C "$src" rev-parse HEAD)
# Outputs (results/, reference_data/) do not count, as in cmake/git_commit.cmake.
[[ -n "$(git -C "$src" status --porcelain --untracked-files=no -- . ':!results' ':!reference_data')" ]] && want="$want-dirty"
got=$("$bin" version --json | /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["git_commit"])')
if [[ "$got" != "$want" ]]; then
  echo "the program says it was built from $got, the checkout is at $want (rebuild after committing)"
  exit 1
fi
echo "built from $got"
