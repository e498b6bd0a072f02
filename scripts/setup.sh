#!/usr/bin/env bash
# scripts/setup.sh [demo|test]: installs the Debian packages of scripts/packages.txt that are
# missing (idempotent), configures CMake and builds into build/. `demo` installs only what the
# build needs and builds only the `rayset` binary; `test` (the default) installs the test
# packages too, playwright-core from tools/browser/package-lock.json, and builds everything.
# Safe to run again: it skips what is done.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${RAYSET_BUILD_DIR:-$root/build}
purpose=${1:-test}
[[ "$purpose" == demo || "$purpose" == test ]] || {
  echo "setup: usage: $0 [demo|test], not '$purpose'" >&2
  exit 2
}

missing=()
while read -r pkg tag; do
  [[ -z "$pkg" || "$pkg" == \#* ]] && continue
  [[ "$tag" == test && "$purpose" == demo ]] && continue
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] && continue
  # NodeSource's nodejs carries its own npm and conflicts with Debian's npm package.
  [[ "$pkg" == npm ]] && command -v npm >/dev/null && continue
  missing+=("$pkg")
done <"$root/scripts/packages.txt"

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [[ "$purpose" == test ]]; then
  browser="$root/tools/browser"
  if ! cmp -s "$browser/package-lock.json" "$browser/node_modules/.installed-lock.json"; then
    echo "setup: installing playwright-core into tools/browser/node_modules"
    (cd "$browser" && npm ci --no-audit --no-fund --loglevel=error)
    cp "$browser/package-lock.json" "$browser/node_modules/.installed-lock.json"
  fi
fi

# A demo-only build leaves out the tests and the benchmarks; `test` turns them on.
tests=$([[ "$purpose" == test ]] && echo ON || echo OFF)
if [[ ! -f "$build_dir/build.ninja" ]] ||
  { [[ "$tests" == ON ]] && grep -q '^RAYSET_BUILD_TESTS:BOOL=OFF' "$build_dir/CMakeCache.txt"; }; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DRAYSET_BUILD_TESTS="$tests" -DRAYSET_BUILD_BENCH="$tests"
fi
if [[ "$purpose" == demo ]]; then
  cmake --build "$build_dir" --parallel "$(nproc)" --target rayset
else
  cmake --build "$build_dir" --parallel "$(nproc)"
fi
