#!/usr/bin/env bash
# The README's test command: installs what is missing, builds the CI preset (release,
# warnings as errors) and the sanitizer preset, and runs the tests under both.
#   bash ci/test.sh            # unit + regression + quick pipeline
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/install-deps.sh
for preset in ci dev; do
  echo "== build: $preset"
  bash ci/build.sh "$preset"
done
echo "== tests: ci preset (release, -Werror)"
ctest --preset ci -j "$(nproc)"
echo "== tests: dev preset (ASan + UBSan), unit and regression"
ctest --preset dev -j "$(nproc)" -LE slow
