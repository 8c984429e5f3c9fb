#!/usr/bin/env bash
# Makes the Python module built in BUILD (default build/) importable by Debian's python3:
# writes triflock.pth, naming BUILD/python, into the first site-packages folder of
# /usr/bin/python3 (/usr/local/lib/python3.11/dist-packages on Debian 12; as root, or
# through sudo). The module stays where the build puts it, so a rebuild is seen at once
# (docs/python.md, "Building and importing").
#   tools/python-path.sh [BUILD]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "${1:-build}" && pwd)
python=${PYTHON:-/usr/bin/python3}
if ! ls "$build"/python/triflock/_triflock*.so >/dev/null 2>&1; then
  echo "python-path: no Python module in $build/python/triflock (is pybind11 installed? see docs/python.md)" >&2
  exit 2
fi
site=$("$python" -c 'import site; print(site.getsitepackages()[0])')
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO mkdir -p "$site"
echo "$build/python" | $SUDO tee "$site/triflock.pth" >/dev/null
"$python" -c 'import triflock' && echo "python-path: $site/triflock.pth -> $build/python ($python -c 'import triflock' works)"
