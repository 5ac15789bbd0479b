#!/usr/bin/env bash
# Installs every build and test dependency of circumspect from Debian 12 packages.
# Idempotent: packages already present are left alone, so a warm machine pays only the dpkg query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build g++ git
  libcgal-dev libboost-dev libgmp-dev libmpfr-dev
  catch2 libcli11-dev nlohmann-json3-dev libqhull-dev
  libgtest-dev
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: must run as root to install packages (or install them yourself)" >&2
  exit 2
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
