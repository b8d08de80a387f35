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
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium
  slurmctld slurmd slurm-client munge
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The web viewer (viewer/) needs Node.js >= 20.19 with npm (Vite's minimum; Debian 12's own nodejs is
# 18, too old): not installed here, only checked.
if ! node -e 'const [a, b] = process.versions.node.split(".").map(Number); process.exit(a > 20 || (a === 20 && b >= 19) ? 0 : 1)' 2>/dev/null ||
  ! command -v npm >/dev/null 2>&1; then
  echo "install-deps: the viewer needs Node.js >= 20.19 and npm (found node $(node --version 2>/dev/null || echo none))" >&2
  exit 1
fi

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "install-deps: missing packages (${missing[*]}) and not root; run as root or install sudo" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
