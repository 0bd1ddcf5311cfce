#!/usr/bin/env bash
# Shared set-up for ./kinviz and ./run-tests: installs the Debian packages listed in
# packages.txt that are missing, then configures and builds kinviz in the given folder.
# Usage: source tools/setup.sh; kinviz_install_packages; kinviz_build BUILD_DIR [cmake args...]
set -euo pipefail

KINVIZ_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

kinviz_log() { printf 'kinviz: %s\n' "$*" >&2; }

# Installs the packages of packages.txt that dpkg does not report as installed.
kinviz_install_packages() {
  local wanted=() missing=() why=() name line
  while IFS= read -r line; do
    line="${line%%#*}"
    name="$(echo "$line" | tr -d '[:space:]')"
    [ -n "$name" ] && wanted+=("$name")
  done <"$KINVIZ_ROOT/packages.txt"
  for name in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$name" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$name")
      why+=("$(grep -E "^$name[[:space:]]" "$KINVIZ_ROOT/packages.txt" | sed 's/^[^#]*#[[:space:]]*//')")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  kinviz_log "installing ${#missing[@]} missing Debian package(s):"
  local i
  for i in "${!missing[@]}"; do kinviz_log "  ${missing[$i]} (${why[$i]})"; done
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { kinviz_log "not root and no sudo: install them by hand"; exit 1; }
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Configures (first time) and builds BUILD_DIR; extra arguments go to cmake's configure step.
kinviz_build() {
  local dir="$1"; shift
  # Configure the first time, and again whenever options are given (cheap when nothing changed).
  if [ ! -f "$dir/build.ninja" ] || [ $# -gt 0 ]; then
    cmake -S "$KINVIZ_ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  fi
  cmake --build "$dir" -j2 -- ${KINVIZ_NINJA_TARGETS:-}
}
