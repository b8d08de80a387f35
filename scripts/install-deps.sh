#!/usr/bin/env bash
# Installs the Debian 12 packages swarm-inspect needs. Idempotent: installs only what is missing,
# and does nothing (no apt-get update, no root needed) when everything is already there.
set -euo pipefail

# clang and libclang-rt-14-dev (libFuzzer) are for `make fuzz` only; slurmctld, slurmd, slurm-client
# and munge for the one-node Slurm test (ctest -L slurm, scripts/slurm-local.sh): their install scripts
# cannot start services here, which is harmless (slurm-local.sh starts its own daemons).
packages=(
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev
  libembree-dev libtbb-dev libeigen3-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libtinyxml2-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium
  slurmctld slurmd slurm-client munge
)

# shellcheck source=apt-missing.sh
source "$(dirname "$0")/apt-missing.sh"
mapfile -t missing < <(apt_missing "${packages[@]}")

# The web viewer (viewer/) needs Node.js >= 20.19 with npm (Vite's minimum). Debian's nodejs and npm
# are installed when there is no node or npm at all; Debian 12's nodejs is 18, too old for the viewer:
# then everything else is built and tested and the viewer is skipped, with one line saying so (below).
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  mapfile -t -O "${#missing[@]}" missing < <(apt_missing nodejs npm)
fi

viewer_note() {
  local why
  if ! why=$(bash "$(dirname "$0")/node-check.sh"); then
    echo "install-deps: $why: the web viewer and its browser tests are skipped, everything else is built and" \
      "tested (report.html needs no Node); for the viewer install Node.js >= 20.19 with npm (nodejs.org," \
      "NodeSource or nvm), then run make build again"
  fi
}

if [ ${#missing[@]} -eq 0 ]; then
  viewer_note
  exit 0
fi

apt_install install-deps "${missing[@]}"
viewer_note
