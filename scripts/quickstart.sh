#!/usr/bin/env bash
# The README's two commands:
#   scripts/quickstart.sh demo [phosphor demo flags…]  install, build, run the demo into out/
#   scripts/quickstart.sh test                         install, build, run the whole test suite
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
what="${1:-}"
shift || true
jobs="$(nproc 2>/dev/null || echo 2)"

bash scripts/install-deps.sh

build() {  # build DIR [cmake args…]
  local dir="$1"
  shift
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}

case "$what" in
  demo)
    build build -DPHOSPHOR_BUILD_TESTS=OFF
    if [[ " $* " == *" --out "* || " $* " == *" -o "* ]]; then
      ./build/tools/phosphor/phosphor demo "$@"
    else
      ./build/tools/phosphor/phosphor demo --out out "$@"
    fi
    ;;
  test)
    build build -DPHOSPHOR_BUILD_TESTS=ON
    ctest --test-dir build --output-on-failure -j "$jobs"
    ;;
  *)
    echo "usage: scripts/quickstart.sh demo [flags] | test" >&2
    exit 2
    ;;
esac
