#!/usr/bin/env bash
# Installs, idempotently, the Debian packages cuefusion needs that are missing.
# Not root and something missing: prints the exact apt command and fails.
set -euo pipefail
packages=(cmake make g++ pkg-config libopencv-dev libeigen3-dev liblcm-dev liblcm-bin
  libbox2d-dev libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev nlohmann-json3-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0
command="apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "cuefusion needs: ${missing[*]}" >&2
  echo "run as root: apt-get update && $command" >&2
  exit 1
fi
echo "installing: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
$command
