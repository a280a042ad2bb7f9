#!/usr/bin/env bash
# Build, then run the paper's static-obstacle experiments (line, vshape, Table I) with the modified
# force field and regenerate their pictures (docs/img/avoid_*.png) and the README's table.
set -euo pipefail
here=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd -P)
source "$here/env.sh"
bash "$here/install-deps.sh"
bash "$here/build.sh"
exec /usr/bin/python3 "$here/avoidance.py" "$@"
