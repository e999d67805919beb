#!/bin/sh
# Installs the Debian packages Libero builds with, if any is missing. Idempotent: it does
# nothing when everything is there. Needs root (or sudo) only when something must be installed.
set -eu

PACKAGES="build-essential cmake pkg-config git ca-certificates
  libeigen3-dev libyaml-cpp-dev libpugixml-dev libopencv-dev liblua5.4-dev
  catch2 libbenchmark-dev libcli11-dev clang-format ffmpeg"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
[ -z "$missing" ] && { echo "install-deps: all build dependencies are installed"; exit 0; }

echo "install-deps: installing$missing"
if [ "$(id -u)" -eq 0 ]; then
  SUDO=""
elif command -v sudo >/dev/null 2>&1; then
  SUDO="sudo"
else
  echo "install-deps: these Debian packages are missing and I am not root (and there is no sudo):$missing" >&2
  echo "install-deps: install them as root: apt-get install$missing" >&2
  exit 1
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "install-deps: apt-get not found; Libero's set-up expects Debian 12 (bookworm) or a derivative." >&2
  echo "install-deps: install these packages with your package manager:$missing" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq || { echo "install-deps: apt-get update failed (no network or no Debian mirror?)" >&2; exit 1; }
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null || {
  echo "install-deps: apt-get install failed for:$missing" >&2; exit 1; }
echo "install-deps: done"
