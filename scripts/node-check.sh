#!/usr/bin/env bash
# Is the Node.js on PATH good enough for the web viewer's toolchain (Vite: Node.js >= 20.19, with npm)?
# Exit 0 if so; else exit 1 and print one line saying what was found. Reads `node --version` only, so
# that it never runs a script with an old or broken node.
set -uo pipefail
min_major=20
min_minor=19
if ! command -v node >/dev/null 2>&1; then
  echo "no Node.js found (the viewer needs Node.js >= $min_major.$min_minor with npm)"
  exit 1
fi
version=$(node --version 2>/dev/null | head -n 1)
if ! [[ $version =~ ^v([0-9]+)\.([0-9]+)\. ]]; then
  echo "node --version printed '$version', not a version (the viewer needs Node.js >= $min_major.$min_minor)"
  exit 1
fi
major=${BASH_REMATCH[1]}
minor=${BASH_REMATCH[2]}
if ((major < min_major || (major == min_major && minor < min_minor))); then
  echo "Node.js ${version#v} found, the viewer needs >= $min_major.$min_minor"
  exit 1
fi
if ! command -v npm >/dev/null 2>&1; then
  echo "Node.js ${version#v} found but no npm (the viewer installs its packages with npm ci)"
  exit 1
fi
exit 0
