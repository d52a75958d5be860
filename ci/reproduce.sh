#!/usr/bin/env bash
# The README's main job: installs what is missing, builds the release preset and
# reproduces Figures 1-2 of Pähtz et al. (GRL 2015) into results/paper-reproduction/.
#   bash ci/reproduce.sh [extra flags for `saltation reproduce`]
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/install-deps.sh
bash ci/build.sh release
exec build/release/apps/saltation reproduce --out results/paper-reproduction "$@"
