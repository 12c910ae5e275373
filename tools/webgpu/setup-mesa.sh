#!/usr/bin/env bash
# A private copy of Mesa 25's software Vulkan driver (lavapipe) from Debian
# bookworm-backports, for Dawn: its Vulkan back end needs what Mesa 22.3.6's
# lavapipe lacks (dynamic indexing of uniform arrays). Unpacked into PREFIX
# (default target/mesa25) with an ICD file of its own; the system driver,
# which wgpu's tests use, stays as it is. Select it for one process with
#   VK_ICD_FILENAMES=$PREFIX/lvp.json LD_LIBRARY_PATH=$PREFIX/usr/lib/x86_64-linux-gnu
set -euo pipefail
PREFIX="$(realpath -m "${1:-target/mesa25}")"
if [ -f "$PREFIX/lvp.json" ]; then
    echo "mesa: $PREFIX already set up"
    exit 0
fi
SUDO=""
if [ "$(id -u)" != "0" ]; then SUDO="sudo"; fi
policy="$(apt-cache policy mesa-vulkan-drivers 2>/dev/null || true)"
if [[ "$policy" != *bookworm-backports* ]]; then
    $SUDO tee /etc/apt/sources.list.d/lighting-backports.sources >/dev/null <<'SRC'
Types: deb
URIs: http://deb.debian.org/debian
Suites: bookworm-backports
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    $SUDO apt-get update >/dev/null
fi
mkdir -p "$PREFIX/debs"
chmod 777 "$PREFIX/debs"
(cd "$PREFIX/debs" && apt-get download \
    mesa-vulkan-drivers/bookworm-backports libdrm2/bookworm-backports \
    libdrm-amdgpu1/bookworm-backports >/dev/null 2>&1)
for d in "$PREFIX"/debs/*.deb; do dpkg -x "$d" "$PREFIX"; done
lib="$PREFIX/usr/lib/x86_64-linux-gnu/libvulkan_lvp.so"
test -f "$lib"
sed "s|\"library_path\": \"[^\"]*\"|\"library_path\": \"$lib\"|" \
    "$PREFIX/usr/share/vulkan/icd.d/lvp_icd.json" > "$PREFIX/lvp.json"
echo "mesa: lavapipe $(dpkg-deb -f "$PREFIX"/debs/mesa-vulkan-drivers_*.deb Version) in $PREFIX"
