#!/usr/bin/env bash
# Builds the browser report template viewer/dist/report.html (npm ci && npm run build in viewer/).
# Idempotent: installs packages only when package-lock.json is newer than node_modules, and builds
# only when a viewer source is newer than the template. --force rebuilds anyway.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
viewer="$root/viewer"
force=0
[[ "${1:-}" == "--force" ]] && force=1

command -v npm >/dev/null || { echo "build-viewer: npm not found: install Node.js 20 and npm" >&2; exit 2; }
cd "$viewer"

stamp=node_modules/.package-lock.json
if [[ $force == 1 || ! -f $stamp || package-lock.json -nt $stamp || package.json -nt $stamp ]]; then
  npm ci --no-audit --no-fund
fi

out=dist/report.html
newer=""
if [[ -f $out && $force == 0 ]]; then
  newer="$(find report.html vite.config.js package-lock.json src -newer "$out" -print -quit)"
fi
if [[ $force == 1 || ! -f $out || -n $newer ]]; then
  npm run --silent build -- --logLevel warn
  echo "build-viewer: wrote viewer/$out ($(wc -c <"$out") bytes)"
else
  echo "build-viewer: viewer/$out is up to date"
fi
