#!/usr/bin/env bash
# Installs the Debian packages named on the command line that are not installed yet (as root, or
# through sudo; one apt-get update first). The other tools/ scripts call it with what they need.
# --no-install-recommends (first) leaves out what the packages only recommend: tools/firmware.sh
# needs it, as the cross toolchain's and qemu's recommends are over 2 GB (every multilib of
# libstdc++, a desktop for qemu's display).
#   tools/install-packages.sh [--no-install-recommends] PACKAGE...
set -euo pipefail
apt_options=()
if [ "${1:-}" = --no-install-recommends ]; then
  apt_options+=(--no-install-recommends)
  shift
fi
missing=()
for p in "$@"; do
  if [ "$p" = npm ]; then
    command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
  else
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y "${apt_options[@]}" "${missing[@]}"
fi
