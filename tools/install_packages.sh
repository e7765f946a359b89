#!/usr/bin/env bash
# Installs the Debian packages of tools/debian_packages.txt that are missing
# (apt-get; sudo when not root). Quiet and quick when nothing is missing.
set -euo pipefail
list="$(dirname "$0")/debian_packages.txt"

missing=()
while read -r package; do
  [[ -z "$package" || "$package" == \#* ]] && continue
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done <"$list"

if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
