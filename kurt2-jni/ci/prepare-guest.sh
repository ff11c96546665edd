#!/usr/bin/env bash
# Prepares the qemu guest that runs the SocketCAN tests (see recipes/socketcan-qemu.md):
# Debian's own kernel (the package linux-image-amd64 depends on, fetched with apt-get download and
# unpacked with dpkg-deb, never installed), decompressed to an ELF vmlinux, and the CAN, vcan and
# 9p modules it needs. Idempotent: does nothing when the cache already holds a complete guest.
# Usage: prepare-guest.sh [CACHE_DIR]   (default /var/cache/kurt2-jni-guest)
set -euo pipefail
cache="${1:-${KURT2_GUEST_CACHE:-/var/cache/kurt2-jni-guest}}"
format=2   # bump when the set of modules or the layout changes
if [ "$(cat "$cache/ready" 2>/dev/null)" = "$format" ]; then
  exit 0
fi
mkdir -p "$cache"
work="$(mktemp -d "$cache/prep.XXXXXX")"
trap 'rm -rf "$work"' EXIT
cd "$work"

pkg="$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/^ *Depends: \(linux-image-[0-9].*\)$/\1/p' | head -1)"
if [ -z "$pkg" ]; then
  apt-get update -qq
  pkg="$(apt-cache depends linux-image-amd64 | sed -n 's/^ *Depends: \(linux-image-[0-9].*\)$/\1/p' | head -1)"
fi
[ -n "$pkg" ] || { echo "prepare-guest: cannot tell which kernel package linux-image-amd64 depends on" >&2; exit 1; }
if ! apt-get download "$pkg" >/dev/null 2>&1; then
  apt-get update -qq
  apt-get download "$pkg"
fi
deb="$(ls ./*.deb | head -1)"
mkdir root
dpkg-deb --fsys-tarfile "$deb" | tar -x -C root --wildcards './boot/vmlinuz-*' './lib/modules/*'
version="$(ls root/lib/modules | head -1)"
mods=root/lib/modules/$version

# The ELF inside the bzImage boots faster under TCG (no decompression in the guest).
vmlinuz="$(ls root/boot/vmlinuz-* | head -1)"
off="$(LC_ALL=C grep -obUaP '\xFD7zXZ\x00' "$vmlinuz" | head -1 | cut -d: -f1 || true)"
[ -n "$off" ] || { echo "prepare-guest: no xz stream in $vmlinuz" >&2; exit 1; }
tail -c +"$((off + 1))" "$vmlinuz" | xz -dc > vmlinux 2>/dev/null || true
head -c 4 vmlinux | grep -q 'ELF' || { echo "prepare-guest: $vmlinuz did not decompress to an ELF" >&2; exit 1; }

# The modules, uncompressed (busybox insmod may not read .ko.xz), in dependency order: the package
# ships no modules.dep (depmod makes it on install), so each module's "depends=" modinfo is read.
mkdir -p modules
declare -A seen=()
order=()
add_module() {
  local m="$1" f dep
  m="${m//-/_}"
  [ -n "${seen[$m]:-}" ] && return 0
  seen[$m]=1
  f="$(find "$mods" \( -name "$m.ko*" -o -name "${m//_/-}.ko*" \) | head -1)"
  [ -n "$f" ] || { echo "prepare-guest: module $m not in the kernel package" >&2; return 1; }
  case "$f" in
    *.xz) xz -dc "$f" > "modules/$m.ko" ;;
    *.zst) zstd -dc "$f" > "modules/$m.ko" ;;
    *) cp "$f" "modules/$m.ko" ;;
  esac
  for dep in $(LC_ALL=C strings -a "modules/$m.ko" | sed -n 's/^depends=//p' | tr ',' ' '); do
    add_module "$dep"
  done
  order+=("$m")
}
for m in virtio_pci virtio_mmio 9pnet_virtio 9p overlay can can_raw can_bcm vcan vxcan sch_netem; do
  add_module "$m"
done
printf '%s\n' "${order[@]}" > modules/order

rm -rf "$cache/vmlinux" "$cache/modules"
mv vmlinux modules "$cache/"
echo "$pkg $version" > "$cache/kernel"
echo "$format" > "$cache/ready"
echo "prepare-guest: $pkg ($version) in $cache"
