#!/usr/bin/env bash
# Installs missing packages, builds PartScope (Release) and opens the app.
#   ./run.sh                 opens the bundled examples
#   ./run.sh path/mesh.off   opens that mesh (or a folder of shapes)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
cmake/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPARTSCOPE_BUILD_TESTS=OFF >/dev/null
cmake --build build --target partscope partscope-cli
if [ $# -eq 0 ]; then set -- examples/octopus/125.off; fi
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "No display found (DISPLAY is unset). To try the app headless: xvfb-run -a build/bin/partscope $*" >&2
  exit 1
fi
exec build/bin/partscope "$@"
