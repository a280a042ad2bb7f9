#!/usr/bin/env bash
# Build, then regenerate the README's results table from the runner's output (480 runs).
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
bash "$here/install-deps.sh"
bash "$here/build.sh"
exec /usr/bin/python3 "$here/results_table.py" "$@"
