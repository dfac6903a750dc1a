#!/usr/bin/env bash
# Runs a statically linked test binary inside a small VM whose kernel has SocketCAN and vcan.
#   run-vm-test.sh TEST_BINARY WORK_DIR [TEST ARGS...]
# WORK_DIR caches the Debian kernel (downloaded once with apt-get download) and holds the initramfs.
# The VM: Debian's linux-image-6.1.0-*-amd64 (the cloud kernel has no CAN), booted as an uncompressed
# vmlinux through PVH with qboot under TCG, and a BusyBox initramfs that loads can, can-raw, can-dev
# and vcan, makes vcan0 (CAN FD, mtu 72) and vcan1 (classic), and runs the test.
# Exit status: the test's; 77 (skip) only where qemu cannot run at all.
set -euo pipefail

test_binary=$(readlink -f "$1")
work_dir=$2
shift 2
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*" >&2; exit 1; }

command -v qemu-system-x86_64 >/dev/null || skip "qemu-system-x86_64 is not installed (Debian package qemu-system-x86)"
qboot=/usr/share/qemu/qboot.rom
[[ -r $qboot ]] || skip "$qboot is missing (Debian package qemu-system-data)"
busybox=$(command -v busybox || true)
[[ -n $busybox ]] || fail "busybox is not installed (Debian package busybox-static)"
is_static() { ! readelf -l "$1" 2>/dev/null | grep -q INTERP && readelf -h "$1" >/dev/null 2>&1; }
is_static "$busybox" || fail "$busybox is not a static executable (install busybox-static)"
command -v cpio >/dev/null || fail "cpio is not installed"
is_static "$test_binary" || fail "$test_binary is not a statically linked executable"

mkdir -p "$work_dir/kernel"
kernel_dir=$(readlink -f "$work_dir/kernel")
modules=(net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko)

# The uncompressed kernel: find the first compressed stream in the bzImage and unpack it.
extract_vmlinux() {
  local image=$1 out=$2 magic offset
  for magic in '\xfd7zXZ\x00:xz -dc --single-stream' '\x28\xb5\x2f\xfd:zstd -dcq' '\x1f\x8b\x08:gzip -dcq'; do
    offset=$(LC_ALL=C grep -obUaP "${magic%%:*}" "$image" | head -1 | cut -d: -f1 || true)
    [[ -n $offset ]] || continue
    if tail -c +$((offset + 1)) "$image" | ${magic#*:} > "$out.part" 2>/dev/null || [[ -s $out.part ]]; then
      if [[ $(head -c 4 "$out.part" | od -An -c | tr -d ' ') == '177ELF' ]]; then mv "$out.part" "$out"; return 0; fi
    fi
  done
  rm -f "$out.part"
  return 1
}

fetch_kernel() {
  local package
  package=$(apt-cache search --names-only '^linux-image-6\.1\.0-[0-9]+-amd64-unsigned$' | cut -d' ' -f1 | sort -V | tail -1)
  [[ -n $package ]] || fail "apt-cache knows no linux-image-6.1.0-*-amd64-unsigned package (apt-get update?)"
  echo "fetching $package into $kernel_dir (once)"
  local download=$kernel_dir/download
  rm -rf "$download" && mkdir -p "$download"
  (cd "$download" && apt-get download -q "$package" >/dev/null 2>&1) || fail "apt-get download $package failed"
  local deb
  deb=$(ls "$download"/*.deb)
  dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$download" --wildcards './boot/vmlinuz-*' \
    $(printf "./lib/modules/*/kernel/%s* " "${modules[@]}")
  extract_vmlinux "$download"/boot/vmlinuz-* "$download/vmlinux" || fail "no compressed kernel found in the bzImage"
  mkdir -p "$download/modules"
  for module in "${modules[@]}"; do
    local found
    found=$(ls "$download"/lib/modules/*/kernel/"$module"* | head -1)
    case $found in
      *.xz) xz -dc "$found" > "$download/modules/$(basename "$module")" ;;
      *.zst) zstd -dcq "$found" > "$download/modules/$(basename "$module")" ;;
      *) cp "$found" "$download/modules/$(basename "$module")" ;;
    esac
  done
  rm -rf "$kernel_dir/vmlinux" "$kernel_dir/modules"
  mv "$download/vmlinux" "$download/modules" "$kernel_dir/"
  echo "$package" > "$kernel_dir/package"
  rm -rf "$download"
}
[[ -s $kernel_dir/vmlinux && -s $kernel_dir/modules/vcan.ko ]] || fetch_kernel

root=$(mktemp -d "$work_dir/initramfs.XXXXXX")
trap 'rm -rf "$root"' EXIT
mkdir -p "$root"/{bin,dev,proc,sys,tmp,modules}
cp "$busybox" "$root/bin/busybox"
cp "$kernel_dir"/modules/*.ko "$root/modules/"
strip -o "$root/test" "$test_binary" 2>/dev/null || cp "$test_binary" "$root/test"
printf '%q ' "$@" > "$root/test-args"
cat > "$root/init" <<'INIT'
#!/bin/busybox sh
/bin/busybox --install -s /bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
for module in can can-raw can-dev vcan; do insmod /modules/$module.ko || echo "insmod $module failed"; done
ip link add dev vcan0 type vcan && ip link set vcan0 mtu 72 && ip link set vcan0 up
ip link add dev vcan1 type vcan && ip link set vcan1 mtu 16 && ip link set vcan1 up
ip link set lo up
echo "VM kernel up and vcan ready after $(cut -d' ' -f1 /proc/uptime) s of guest time"
eval "/test $(cat /test-args)"
echo "RAVON_VM_RESULT=$?"
poweroff -f
INIT
chmod +x "$root/init"
(cd "$root" && find . | cpio -o -H newc --quiet) > "$root.cpio"
trap 'rm -rf "$root" "$root.cpio"' EXIT

start_ms=$(( $(date +%s%N) / 1000000 ))
log=$(mktemp "$work_dir/console.XXXXXX")
trap 'rm -rf "$root" "$root.cpio" "$log"' EXIT
set +e
timeout 120 qemu-system-x86_64 -accel tcg -m 256 -smp 1 -nodefaults -nographic -no-reboot \
  -bios "$qboot" -kernel "$kernel_dir/vmlinux" -initrd "$root.cpio" \
  -append "console=ttyS0 quiet panic=-1" -serial stdio </dev/null 2>&1 | tee "$log"
qemu_status=${PIPESTATUS[0]}
set -e
elapsed_ms=$(( $(date +%s%N) / 1000000 - start_ms ))
result=$(grep -ao 'RAVON_VM_RESULT=[0-9]*' "$log" | tail -1 | cut -d= -f2 || true)
echo "VM boot to result: $((elapsed_ms / 1000)).$(printf %03d $((elapsed_ms % 1000))) s (kernel $(cat "$kernel_dir/package" 2>/dev/null || echo cached))"
if [[ -z $result ]]; then
  if [[ $qemu_status -ne 0 && $qemu_status -ne 124 ]] && ! grep -qa "insmod\|Power down\|Kernel panic" "$log"; then
    skip "qemu could not run here (exit status $qemu_status): $(head -1 "$log")"
  fi
  fail "the VM gave no result (qemu exit status $qemu_status)"
fi
exit "$result"
