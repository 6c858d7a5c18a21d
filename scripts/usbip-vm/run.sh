#!/usr/bin/env bash
# On demand, not in CI: a real Linux kernel attaches `phosphor serve-usbip` with
# `usbip attach` (vhci-hcd) and phosphor, inside that guest, pushes a frame through the
# kernel's USB stack to the simulated GUD display on the host.
#
# The build machines have no vhci-hcd, so this boots Debian's own kernel under QEMU (TCG
# software emulation; no KVM needed) with a busybox initramfs holding usbip, the modules
# and the phosphor binary. QEMU's user-mode network lets the guest reach the host's
# loopback as 10.0.2.2, where serve-usbip listens. Afterwards the levels the display holds
# are compared with what `phosphor push --to sim:` shows for the same input.
#
#   scripts/usbip-vm/run.sh [build-dir]     (default: build; needs tools/phosphor/phosphor)
#
# Packages: scripts/usbip-vm/packages.txt (qemu-system-x86, installed here on request);
# the guest's kernel, usbip and busybox are fetched as .debs with `apt-get download` into
# $build/usbip-vm and unpacked, never installed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
phosphor="$build/tools/phosphor/phosphor"
work="$build/usbip-vm"
kver=6.1.0-58-amd64
display=ssd1306-128x64

[ -x "$phosphor" ] || { echo "usbip-vm: no $phosphor; build first" >&2; exit 1; }
command -v qemu-system-x86_64 >/dev/null || {
  echo "usbip-vm: qemu-system-x86_64 missing: apt-get install -y --no-install-recommends $(sed 's/#.*//' "$root/scripts/usbip-vm/packages.txt" | xargs)" >&2
  exit 1
}

mkdir -p "$work/debs"
cd "$work/debs"
for pkg in "linux-image-$kver" usbip busybox-static; do
  ls "${pkg}"_*.deb >/dev/null 2>&1 || apt-get download "$pkg" >/dev/null
done
rm -rf "$work/unpacked" "$work/initramfs"
for deb in *.deb; do dpkg-deb -x "$deb" "$work/unpacked"; done
kernel="$work/unpacked/boot/vmlinuz-$kver"
mods="$work/unpacked/lib/modules/$kver/kernel"

# ---- the initramfs -------------------------------------------------------------------------
ir="$work/initramfs"
# usbip keeps its attach records in /var/run/vhci_hcd and names devices from usb.ids.
mkdir -p "$ir"/{bin,sbin,dev,proc,sys,tmp,mods,lib,lib64,usr/share/misc,var/run/vhci_hcd}
cp "$work/unpacked/bin/busybox" "$ir/bin/busybox"
for tool in sh mount insmod ip sleep cat ls poweroff echo grep find; do ln -s busybox "$ir/bin/$tool"; done
# Load order from each module's depends= (there is no modules.dep in an unpacked .deb).
for m in usb/common/usb-common usb/core/usbcore usb/usbip/usbip-core usb/usbip/vhci-hcd net/ethernet/intel/e1000/e1000; do
  cp "$mods/drivers/$m.ko" "$ir/mods/"
done
cp "$work/unpacked/usr/sbin/usbip" "$ir/sbin/usbip"
printf '1d50  OpenMoko, Inc.\n\t614d  GUD display (phosphor serve-usbip)\n' > "$ir/usr/share/misc/usb.ids"
cp "$phosphor" "$ir/bin/phosphor"
# The host's shared libraries for usbip and phosphor (same Debian release as the guest's).
for bin in "$ir/sbin/usbip" "$ir/bin/phosphor"; do
  ldd "$bin" | awk '$2 == "=>" && $3 ~ /^\// {print $3} $1 ~ /^\// {print $1}' | while read -r lib; do
    mkdir -p "$ir$(dirname "$lib")"
    cp -L "$lib" "$ir$lib"
  done
done

# ---- host side: the display, on a free port ----------------------------------------------
out="$work/display"
rm -rf "$out"
"$phosphor" serve-usbip --display "$display" --port 0 --once --out "$out" > "$work/serve.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 100); do grep -q listening "$work/serve.log" && break; sleep 0.1; done
cat "$work/serve.log"
port=$(sed -n 's/.*listening on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$work/serve.log")
[ -n "$port" ] || { echo "usbip-vm: serve-usbip did not start" >&2; exit 1; }

# The picture the guest pushes: a grey ramp with a bright square.
python3 - "$ir/in.pgm" <<'PY'
import sys
w, h = 160, 96
px = bytes(255 if 60 < x < 90 and 30 < y < 60 else x * 255 // (w - 1) for y in range(h) for x in range(w))
open(sys.argv[1], "wb").write(b"P5 %d %d 255\n" % (w, h) + px)
PY

cat > "$ir/init" <<EOF
#!/bin/sh
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
for m in usb-common usbcore usbip-core vhci-hcd e1000; do insmod /mods/\$m.ko || echo "usbip-vm: insmod \$m failed"; done
ip link set lo up
ip link set eth0 up
ip addr add 10.0.2.15/24 dev eth0
ip route add default via 10.0.2.2
echo "usbip-vm: guest kernel \$(cat /proc/sys/kernel/osrelease), attaching 10.0.2.2:$port busid 1-1"
usbip --tcp-port $port list -r 10.0.2.2
usbip --tcp-port $port attach -r 10.0.2.2 -b 1-1 && echo "usbip-vm: attach ok" || echo "usbip-vm: attach FAILED"
for i in 1 2 3 4 5 6 7 8 9 10; do
  for d in /sys/bus/usb/devices/*; do
    [ -f \$d/idVendor ] && [ "\$(cat \$d/idVendor)" = 1d50 ] && found=\$d
  done
  [ -n "\$found" ] && break
  sleep 1
done
if [ -n "\$found" ]; then
  echo "usbip-vm: kernel enumerated \$found: \$(cat \$found/idVendor):\$(cat \$found/idProduct) \"\$(cat \$found/manufacturer) \$(cat \$found/product)\" speed \$(cat \$found/speed)"
  ls /dev/bus/usb/*/
  phosphor push /in.pgm --to usb --display $display --method ordered2 && echo "usbip-vm: push ok" || echo "usbip-vm: push FAILED"
  usbip port
  usbip detach -p 0
else
  echo "usbip-vm: the kernel did not enumerate the device"
fi
echo "usbip-vm: done"
poweroff -f
EOF
chmod +x "$ir/init"
(cd "$ir" && find . | "$work/unpacked/bin/busybox" cpio -o -H newc 2>/dev/null | gzip -1 > "$work/initramfs.gz")

timeout 600 qemu-system-x86_64 -accel tcg -m 1024 -nographic -no-reboot \
  -kernel "$kernel" -initrd "$work/initramfs.gz" -append "console=ttyS0 quiet panic=-1" \
  -netdev user,id=n0 -device e1000,netdev=n0 | tee "$work/guest.log" | grep --line-buffered -E "usbip-vm|usbip:|push:|frame |error"

# serve-usbip --once exits when the guest detaches; if the guest never attached, stop it.
sleep 1
kill $server 2>/dev/null || true
wait $server 2>/dev/null || true
trap - EXIT
grep -q "usbip-vm: push ok" "$work/guest.log" || { echo "usbip-vm: FAILED (guest log: $work/guest.log)" >&2; exit 1; }

# The display must hold what the in-process simulated target shows for the same input.
"$phosphor" push "$ir/in.pgm" --to "sim:$display" --method ordered2 --out "$work/sim" >/dev/null 2>&1
if cmp -s "$out/levels.pgm" "$work/sim/levels.pgm"; then
  echo "usbip-vm: PASS: frame pushed through the guest kernel's vhci-hcd arrived bit-identical ($out/levels.pgm)"
else
  echo "usbip-vm: FAILED: $out/levels.pgm differs from $work/sim/levels.pgm" >&2
  exit 1
fi
