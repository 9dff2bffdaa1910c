#!/usr/bin/env bash
# Installs every build, test and documentation dependency of bubblebed on
# Debian 12 with apt-get. A no-op (no apt-get call at all) when everything is
# present. docs/install.md says what each package is for, and why ParaView
# is not among them.
set -euo pipefail
packages=(cmake g++ make libvtk9-dev libeigen3-dev libosmesa6-dev fonts-dejavu-core
          libcli11-dev libtomlplusplus-dev libgtest-dev libpng-dev zlib1g-dev parallel ffmpeg chromium lammps
          python3-sphinx python3-myst-parser furo graphviz
          jupyter-notebook jupyter-nbconvert python3-nbconvert python3-pandas python3-matplotlib python3-ipykernel)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -q
$sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
