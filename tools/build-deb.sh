#!/usr/bin/env bash
# Builds the Debian package from one command: configures and builds build/ (Release) if needed,
# then CPack writes build/pbrender_VERSION_ARCH.deb and prints its control fields.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target pbrender pbr_install_files
(cd build && cpack -G DEB)
deb="$(ls -t build/pbrender_*.deb | head -n1)"
dpkg-deb -f "$deb" Package Version Depends
echo "$deb"
