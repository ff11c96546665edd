#!/usr/bin/env bash
# Boots Debian's kernel under qemu (TCG) with the host's / shared read-only and SHARED_DIR
# read-write at the same path, loads the CAN modules, brings up vcan0 and runs SCRIPT (a shell
# script under SHARED_DIR) chrooted into the host's root with a clean environment. The script's
# output is written to OUT_DIR/guest.log and its exit status to OUT_DIR/status when it has ended;
# the guest console, which also follows the script's output as it runs, goes to OUT_DIR/console.log.
# Usage: guest-run.sh CACHE_DIR SHARED_DIR OUT_DIR SCRIPT [TIMEOUT_SECONDS]
# Exits with the script's status, 124 on timeout, 125 when the guest never reported one.
set -euo pipefail
cache="$1"; shared="$(cd "$2" && pwd)"; out="$3"; script="$4"; limit="${5:-240}"
mkdir -p "$out"; out="$(cd "$out" && pwd)"
[ -f "$cache/ready" ] || { echo "guest-run: no prepared guest in $cache (run prepare-guest.sh)" >&2; exit 2; }
busybox="$(command -v busybox || true)"
# The initramfs has no libraries: busybox must be the static build (Debian package busybox-static).
lddout="$( [ -n "$busybox" ] && LC_ALL=C ldd "$busybox" 2>&1 || true)"
if [ -z "$busybox" ] || ! grep -q 'not a dynamic executable' <<< "$lddout"; then
  echo "guest-run: a static busybox is missing (apt-get install busybox-static)" >&2; exit 2
fi

initrd="$out/initramfs.cpio.gz"
root="$(mktemp -d "$out/initramfs.XXXXXX")"
trap 'rm -rf "$root"' EXIT
mkdir -p "$root"/{bin,dev,proc,sys,mnt/host,mnt/hosttmp,modules}
# The guest gets a tmpfs on /tmp; a shared folder under the host's /tmp (a checkout in /tmp) keeps
# its top folder there, bound back from the host's /tmp before the tmpfs hides it.
tmptop=""
case "$shared" in /tmp/?*) tmptop="${shared#/tmp/}"; tmptop="${tmptop%%/*}" ;; esac
cp "$busybox" "$root/bin/busybox"
cp "$cache"/modules/*.ko "$cache/modules/order" "$root/modules/"
rm -f "$out/status"
cat > "$root/init" <<INIT
#!/bin/busybox sh
/bin/busybox --install -s /bin
export PATH=/bin
mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev
for m in \$(cat /modules/order); do insmod /modules/\$m.ko 2>/dev/null || echo "init: insmod \$m failed"; done
mount -t 9p -o trans=virtio,version=9p2000.L,msize=262144,cache=loose,ro hostroot /mnt/host
mount -o bind /mnt/host/tmp /mnt/hosttmp
mount -t proc proc /mnt/host/proc; mount -t sysfs sys /mnt/host/sys; mount -t devtmpfs dev /mnt/host/dev
mkdir -p /mnt/host/dev/pts /mnt/host/dev/shm
mount -t devpts devpts /mnt/host/dev/pts; mount -t tmpfs tmpfs /mnt/host/dev/shm
mount -t tmpfs tmpfs /mnt/host/tmp; mount -t tmpfs tmpfs /mnt/host/run
if [ -n "$tmptop" ]; then mkdir -p "/mnt/host/tmp/$tmptop"; mount -o bind "/mnt/hosttmp/$tmptop" "/mnt/host/tmp/$tmptop"; fi
mount -t 9p -o trans=virtio,version=9p2000.L,msize=262144,cache=mmap shared /mnt/host$shared
ip link set up dev lo
ip link add dev vcan0 type vcan && ip link set up vcan0
ip link add dev vcan1 type vcan
# The script's output is kept in the guest's RAM and copied to OUT_DIR at the end, compared and
# copied again if it differs: written straight onto the 9p share, the JUnit runner's output (which
# it writes in one burst when the tests have ended) once never arrived on a loaded host, after the
# script's first line, while the runner's report files and the status did. It is also followed on
# the serial console, so that console.log shows how far a run that timed out came.
: > /guest.log
tail -f /guest.log > /dev/ttyS0 2>/dev/null &
tailpid=\$!
chroot /mnt/host /usr/bin/env -i PATH=/usr/local/bin:/usr/bin:/bin:/usr/sbin:/sbin HOME=/tmp LANG=C.UTF-8 KURT2_GUEST=1 /bin/sh $script > /guest.log 2>&1
rc=\$?
sleep 1; kill \$tailpid 2>/dev/null
for try in 1 2 3; do
  cat /guest.log > /mnt/host$out/guest.log; sync
  cmp -s /guest.log /mnt/host$out/guest.log && break
  echo "init: guest.log arrived incomplete on the share (try \$try)" > /dev/ttyS0
done
echo \$rc > /mnt/host$out/status
sync
umount /mnt/host$shared
poweroff -f
INIT
chmod +x "$root/init"
(cd "$root" && find . | cpio -o -H newc --quiet | gzip -1 > "$initrd")

set +e
timeout --kill-after=5 "$limit" qemu-system-x86_64 -machine q35 -accel tcg,thread=multi -cpu qemu64 -smp 2 -m 2048 \
  -nodefaults -no-user-config -display none -no-reboot \
  -kernel "$cache/vmlinux" -initrd "$initrd" \
  -append "console=ttyS0 quiet panic=-1 rdinit=/init" -serial "file:$out/console.log" \
  -fsdev local,id=hostroot,path=/,security_model=none,readonly=on,multidevs=remap \
  -device virtio-9p-pci,fsdev=hostroot,mount_tag=hostroot \
  -fsdev local,id=shared,path="$shared",security_model=none,multidevs=remap \
  -device virtio-9p-pci,fsdev=shared,mount_tag=shared
rc=$?
set -e
if [ "$rc" = 124 ] || [ "$rc" = 137 ]; then echo "guest-run: qemu timed out after ${limit}s (console: $out/console.log)" >&2; exit 124; fi
[ -f "$out/status" ] || { echo "guest-run: the guest reported no status (qemu exit $rc; console: $out/console.log)" >&2; exit 125; }
exit "$(cat "$out/status")"
