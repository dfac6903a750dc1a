#!/usr/bin/env bash
# Issue 21, defect 5 on the live bench: ravon-fake-stereo serves the simulated world as two GigE cameras
# on loopback and its encoder DSP on an SLCAN pty; ravon-vo reads the cameras through Aravis. It runs the
# bench twice, with the odometry in process (ravon-vo reads the SLCAN adapter) and over DDS from another
# process (ravon-odom-node reads it and publishes /odom), and prints both receive-to-pose latencies and
# the receive-to-publication latency of /vo/odom.
# Usage: scripts/bench-dds-latency.sh [BUILD_DIR (build/default)] [FRAMES (150)] [RUNS (3)]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$root/build/default}" && pwd)
frames=${2:-150}
runs=${3:-3}
apps=$build/apps
export CYCLONEDDS_URI=file://$root/drivers/dds/config/loopback.xml
work=$(mktemp -d /tmp/ravon-bench-dds-latency.XXXXXX)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
for address in 127.0.9.1 127.0.9.2; do
  ip -4 addr show dev lo | grep "inet $address/" >/dev/null || ip addr add "$address/8" dev lo
done

cat >"$work/bench.yaml" <<YAML
name: bench-dds-latency
source: {kind: gige}
cameras:
  left: {id: LATENCY-L, pixel_format: Mono8, rate_hz: 10}
  right: {id: LATENCY-R, pixel_format: Mono8, rate_hz: 10}
  transport: {loopback: true, frame_timeout_ms: 1500}
  pairing: {clock: device, tolerance_ms: 2}
calibration: {format: opencv, path: $root/apps/rig/examples/bench_calibration.yaml}
extrinsics:
  vehicle_from_camera: {translation_m: [0.5, 0.15, 1.5], pitch_deg: 5.729578}
can: {backend: slcan, device: $work/slcan, bitrate: 500000}
wheels: {mode: four_wheel, wheel_radius_m: 0.32, ticks_per_revolution: 2048, wheelbase_m: 1.6, track_m: 1.2}
time: {camera_latency_ms: 4.0, dsp_latency_ms: 1.5, pairing_wait_ms: 50}
YAML

# One bench run; $1: local or dds. Prints ravon-vo's frame count and receive-to-pose line.
bench() {
  local mode=$1 log=$work/$1.log
  "$apps/ravon-fake-stereo/ravon-fake-stereo" --source sim --max-frames 156 --fps 10 --dsp-pty "$work/slcan" \
    --left-address 127.0.9.1 --right-address 127.0.9.2 --left-serial LATENCY-L --right-serial LATENCY-R \
    >"$work/server.log" 2>&1 &
  local server=$!
  for _ in $(seq 120); do [ -e "$work/slcan" ] && break; sleep 0.5; done
  [ -e "$work/slcan" ] || { cat "$work/server.log"; exit 1; }
  local vo=("$apps/ravon-vo/ravon-vo" --config "$work/bench.yaml" --max-frames "$frames" --no-display
    --output "$work/out")
  if [ "$mode" = dds ]; then
    "$apps/ravon-odom-node/ravon-odom-node" --source slcan --slcan-device "$work/slcan" --wheel-radius 0.32 \
      --ticks-per-revolution 2048 --wheelbase 1.6 --track 1.2 --dsp-latency-us 1500 --topic /bench/odom \
      >"$work/node.log" 2>&1 &
    local node=$!
    "${vo[@]}" --odometry-dds /bench/odom >"$log" 2>&1 || { cat "$log"; exit 1; }
    kill "$node"; wait "$node" || true
  else
    "${vo[@]}" >"$log" 2>&1 || { cat "$log"; exit 1; }
  fi
  kill "$server"; wait "$server" || true
  rm -f "$work/slcan"
  echo "$mode: $(grep -E '^frames [0-9]' "$log" | cut -d, -f1-3); $(grep 'latency receive -> pose' "$log")"
  echo "  /vo/odom $(grep -o 'latency receive -> published: [^,]*, p99 [^ ]* ms' "$log")"
}

for run in $(seq "$runs"); do
  echo "--- run $run"
  bench local
  bench dds
done
