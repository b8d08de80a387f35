#!/usr/bin/env bash
# Plain Debian 12 ships Node.js 18, older than the viewer's toolchain needs (>= 20.19). With a fake
# `node` reporting a version on PATH: scripts/node-check.sh tells versions apart; with 18, install-deps
# and `make viewer` say in one line that the viewer is skipped and exit 0, and a configure registers no
# browser test (everything else builds and is tested).
#   usage: old_node_test.sh SOURCE_DIR
set -uo pipefail
src=$1
work=$(mktemp -d /tmp/si-old-node.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "old_node_test: FAIL: $*" >&2; exit 1; }
fake() { printf '#!/bin/sh\necho %s\n' "$1" > "$work/bin/node"; chmod +x "$work/bin/node"; }
mkdir -p "$work/bin"

for ok in v20.19.0 v20.20.1 v22.1.0; do
  fake "$ok"
  PATH="$work/bin:$PATH" bash "$src/scripts/node-check.sh" > /dev/null || fail "node $ok refused"
done
for old in v18.19.0 v20.18.3 v8.0.0 garbage; do
  fake "$old"
  out=$(PATH="$work/bin:$PATH" bash "$src/scripts/node-check.sh") && fail "node $old accepted"
  grep -q "${old#v}" <<< "$out" || fail "node $old: the reason does not name it: $out"
done

fake v18.19.0
out=$(PATH="$work/bin:$PATH" bash "$src/scripts/install-deps.sh" 2>&1) || fail "install-deps exited non-zero: $out"
grep -q "Node.js 18.19.0 found.*the web viewer and its browser tests are skipped" <<< "$out" ||
  fail "install-deps did not say the viewer is skipped: $out"
out=$(PATH="$work/bin:$PATH" make --no-print-directory -C "$src" viewer 2>&1) || fail "make viewer exited non-zero: $out"
[ "$out" = "viewer: skipped (Node.js 18.19.0 found, the viewer needs >= 20.19); everything else is built and tested" ] ||
  fail "make viewer: $out"

# A configure with the old node registers every test but the browser ones.
PATH="$work/bin:$PATH" cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$work/configure.txt" 2>&1 ||
  { cat "$work/configure.txt" >&2; fail "configure failed"; }
grep -q "viewer browser tests skipped: Node.js 18.19.0 found" "$work/configure.txt" || fail "configure did not say why"
tests=$(cd "$work/build" && ctest -N 2>&1) || fail "ctest -N failed: $tests"
grep -q "core_tests" <<< "$tests" ||
  fail "core_tests not registered; ctest -N said: $tests; the configure said: $(tail -20 "$work/configure.txt")"
grep -q "viewer_tests" <<< "$tests" && fail "viewer_tests registered with node 18"
echo "old_node_test: node 18 skips the viewer with one line, exit 0; $(echo "$tests" | grep -c 'Test #') tests registered"
