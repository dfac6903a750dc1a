#!/usr/bin/env bash
# A bounded soak of the full bench (on demand, not in CI): ravon-fake-stereo serving the simulated world
# as two GigE Vision cameras on loopback, the simulated encoder DSP, and ravon-vo in live mode on the
# bench rig. Samples ravon-vo's resident memory (VmRSS) at the start and every 30 s, then prints RSS at
# start and end, the frames processed, the drops and the latency p99 from ravon-vo's summary.
#
#   sudo scripts/soak.sh --minutes 10 --build build/default
#
# The DSP: --dsp fake-stereo (the default) has ravon-fake-stereo serve the simulated world's encoder DSP,
# in step with its images, on an SLCAN adapter emulated on a pty at the rig's can.device (bench.yaml:
# /tmp/ravon-bench-slcan); --dsp slcan leaves the rig's SLCAN adapter to an emulator that --dsp-command
# starts.
#
# --odometry-dds: ravon-odom-node reads that SLCAN adapter in a process of its own and publishes /odom over
# DDS, and ravon-vo takes its odometry from there; with --secure both are enclaves of a keystore made in
# the log folder (ravon-keystore). --map turns on ravon-vo's local map. The figures then also come per
# 10-minute block of the run, from frames.csv: the frames, those without odometry, and the latency from
# the pair's arrival to its pose, p50 and p99.
#
#   sudo scripts/soak.sh --minutes 60 --odometry-dds --secure --map
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$(pwd)

minutes=10
build=build/default
rig=apps/rig/examples/bench.yaml
dsp=fake-stereo
dsp_command=""
odometry_dds=0
secure=0
map=0
sample_s=60
block_s=600
usage() {
  cat <<EOF
usage: $0 [--minutes N] [--build DIR] [--rig FILE] [--dsp fake-stereo|slcan] [--dsp-command CMD]
  --minutes N      soak length (default $minutes)
  --build DIR      build folder holding the programs (default $build)
  --rig FILE       rig file for ravon-vo --config (default $rig)
  --dsp fake-stereo  ravon-fake-stereo serves the simulated DSP at the rig's can.device (default)
  --dsp slcan        the rig's SLCAN adapter; --dsp-command CMD starts the DSP emulator serving it
  --odometry-dds   ravon-odom-node reads the DSP and publishes /odom over DDS; ravon-vo subscribes
  --secure         with --odometry-dds: both as enclaves of a fresh keystore (DDS Security, ENCRYPT)
  --map            ravon-vo builds the local obstacle map (--map)
EOF
}
while (($#)); do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --rig) rig="$2"; shift 2 ;;
    --dsp) dsp="$2"; shift 2 ;;
    --dsp-command) dsp_command="$2"; shift 2 ;;
    --odometry-dds) odometry_dds=1; shift ;;
    --secure) secure=1; shift ;;
    --map) map=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "unknown argument: $1" >&2; usage >&2; exit 2 ;;
  esac
done
[[ "$minutes" =~ ^[0-9]+$ && "$minutes" -gt 0 ]] || { echo "--minutes needs a whole number > 0" >&2; exit 2; }
[[ "$dsp" == fake-stereo || "$dsp" == slcan ]] || { echo "--dsp is fake-stereo or slcan, not '$dsp'" >&2; exit 2; }

((secure == 0 || odometry_dds == 1)) || { echo "--secure needs --odometry-dds" >&2; exit 2; }

vo="$build/apps/ravon-vo/ravon-vo"
fake="$build/apps/ravon-fake-stereo/ravon-fake-stereo"
node="$build/apps/ravon-odom-node/ravon-odom-node"
keystore_app="$build/apps/ravon-keystore/ravon-keystore"
for program in "$vo" "$fake" "$node" "$keystore_app"; do
  [[ -x "$program" ]] || { echo "$program is missing: build it first (cmake --build $build)" >&2; exit 1; }
done
if ! "$vo" --help 2>&1 | grep -q -- '--config'; then
  echo "$vo has no --config (live mode) option: this soak needs ravon-vo's live mode" >&2
  exit 1
fi

work=$(mktemp -d /tmp/ravon-soak.XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT
echo "soak: $minutes min, logs in $work"

# The cameras' addresses, from the rig file (cameras.left.id, cameras.right.id).
addresses=($(awk '/^cameras:/{c=1} c && /^ *id:/{print $2} /^[a-z]/ && !/^cameras:/{c=0}' "$rig"))
((${#addresses[@]} == 2)) || { echo "$rig: expected cameras.left.id and cameras.right.id addresses" >&2; exit 1; }
for address in "${addresses[@]}"; do
  # grep -q would quit early and fail the pipeline (pipefail) with ip's SIGPIPE on a long address list.
  if ! ip -4 addr show dev lo | grep "inet $address/" >/dev/null; then
    ip addr add "$address/8" dev lo 2>/dev/null ||
      { echo "cannot add $address to lo (needs root): ip addr add $address/8 dev lo" >&2; exit 1; }
  fi
done

# The rig's can.device, where the SLCAN driver (ravon-vo's, or ravon-odom-node's) opens the adapter.
device=$(awk '/^can:/{c=1; next} c && /^ *device:/{print $2; exit} /^[a-z]/{c=0}' "$rig")
if [[ -z "$device" && ("$dsp" == fake-stereo || "$odometry_dds" == 1) ]]; then
  echo "$rig: --dsp fake-stereo and --odometry-dds need an SLCAN can.device in the rig" >&2
  exit 1
fi
fake_dsp=()
if [[ "$dsp" == fake-stereo ]]; then
  fake_dsp=(--dsp-pty "$device")
elif [[ -n "$dsp_command" ]]; then
  bash -c "$dsp_command" >"$work/dsp.log" 2>&1 &
  pids+=($!)
  sleep 2
fi

"$fake" --source sim --left-address "${addresses[0]}" --right-address "${addresses[1]}" "${fake_dsp[@]}" \
  </dev/null >"$work/fake-stereo.log" 2>&1 &
pids+=($!)
for ((i = 0; i < 600; ++i)); do
  grep -q '^ready' "$work/fake-stereo.log" && break
  kill -0 "${pids[-1]}" 2>/dev/null || { echo "ravon-fake-stereo ended:" >&2; cat "$work/fake-stereo.log" >&2; exit 1; }
  sleep 1
done
grep -q '^ready' "$work/fake-stereo.log" || { echo "ravon-fake-stereo not ready after 600 s" >&2; exit 1; }

vo_options=()
((map)) && vo_options+=(--map)
node_pid=""
if ((odometry_dds)); then
  # The rig's wheels and DSP latency, for the node's decoder (ravon-vo reads them from the rig itself).
  wheel() { awk -v key="$1" '/^wheels:/{w=1; next} w && $1 == key":" {print $2; exit} /^[a-z]/{w=0}' "$rig"; }
  dsp_latency_ms=$(awk '/^time:/{t=1; next} t && $1 == "dsp_latency_ms:" {print $2; exit} /^[a-z]/{t=0}' "$rig")
  node_options=(--source slcan --slcan-device "$device" --wheel-radius "$(wheel wheel_radius_m)"
    --ticks-per-revolution "$(wheel ticks_per_revolution)" --wheelbase "$(wheel wheelbase_m)"
    --track "$(wheel track_m)" --dsp-latency-us "$(awk -v ms="${dsp_latency_ms:-0}" 'BEGIN {print ms * 1000}')")
  if ((secure)); then
    "$keystore_app" create "$work/keystore" >/dev/null
    "$keystore_app" create-enclave "$work/keystore" /ravon/odom_node --for ravon-odom-node >/dev/null
    "$keystore_app" create-enclave "$work/keystore" /ravon/vo --for ravon-vo >/dev/null
    node_options+=(--keystore "$work/keystore" --enclave /ravon/odom_node)
    vo_options+=(--keystore "$work/keystore" --enclave /ravon/vo)
  fi
  "$node" "${node_options[@]}" </dev/null >"$work/odom-node.log" 2>&1 &
  node_pid=$!
  pids+=($node_pid)
  vo_options+=(--odometry-dds /odom)
fi

"$vo" --config "$rig" --no-display --output "$work/vo-out" "${vo_options[@]}" >"$work/vo.log" 2>&1 &
vo_pid=$!
pids+=($vo_pid)
rss_of() { awk '/^VmRSS:/{print $2}' "/proc/$1/status" 2>/dev/null; }
rss_kb() { rss_of "$vo_pid"; }
rss_line() { echo "VmRSS ravon-vo $(rss_kb) kB${node_pid:+, ravon-odom-node $(rss_of "$node_pid") kB}"; }
sleep 5  # past the start-up (calibration, first frames), so that the first sample is the running size
kill -0 "$vo_pid" 2>/dev/null || { echo "ravon-vo ended at start:" >&2; cat "$work/vo.log" >&2; exit 1; }
rss_start=$(rss_kb)
echo "t=0 s  $(rss_line)" | tee "$work/rss.txt"
end=$((SECONDS + minutes * 60))
next=$((SECONDS + sample_s))
elapsed=0
while ((SECONDS < end)); do
  sleep 1
  kill -0 "$vo_pid" 2>/dev/null || { echo "ravon-vo ended early, see $work/vo.log" >&2; tail -20 "$work/vo.log" >&2; exit 1; }
  if [[ -n "$node_pid" ]] && ! kill -0 "$node_pid" 2>/dev/null; then
    echo "ravon-odom-node ended early, see $work/odom-node.log" >&2; tail -20 "$work/odom-node.log" >&2; exit 1
  fi
  if ((SECONDS >= next)); then
    elapsed=$((elapsed + sample_s))
    rss=$(rss_kb)
    ((elapsed == sample_s)) && rss_warm=$rss
    echo "t=${elapsed} s  $(rss_line)" | tee -a "$work/rss.txt"
    next=$((next + sample_s))
  fi
done
rss_end=$(rss_kb)
kill -INT "$vo_pid"
for ((i = 0; i < 30; ++i)); do kill -0 "$vo_pid" 2>/dev/null || break; sleep 1; done
set +e
wait "$vo_pid"
vo_rc=$?
set -e

echo "=== ravon-vo summary (exit $vo_rc)"
# The summary is the tail of stdout after the per-frame status lines: from "frames N, vo failures ...".
summary=$(sed -n '/^frames [0-9]*, vo failures/,$p' "$work/vo.log")
[[ -n "$summary" ]] || { echo "no summary in $work/vo.log:" >&2; tail -20 "$work/vo.log" >&2; exit 1; }
echo "$summary"
frames=$(sed -n -E 's/^frames ([0-9]+), vo failures.*/\1/p' <<<"$summary")
vision_only=$(sed -n -E 's/^frames [0-9]+, .*vision only ([0-9]+),.*/\1/p' <<<"$summary")
drops=$(sed -n -E 's/^queue .* dropped ([0-9]+),.*/\1/p' <<<"$summary" | awk '{n += $1} END {print n + 0}')
p99_exposure=$(sed -n -E 's/^latency exposure -> pose: .*p99 ([0-9.]+) ms.*/\1/p' <<<"$summary")
p99_receive=$(sed -n -E 's/^latency receive -> pose: .*p99 ([0-9.]+) ms.*/\1/p' <<<"$summary")
echo "=== soak figures ($minutes min, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg))"
echo "RSS start ${rss_start} kB, end ${rss_end} kB, growth $((rss_end - rss_start)) kB"
# The first minute fills the queues, OpenCV's buffers and the pyramids: growth after that is what a leak
# shows.
[[ -n "${rss_warm:-}" ]] && echo "RSS at ${sample_s} s ${rss_warm} kB, growth from there to the end $((rss_end - rss_warm)) kB"
echo "frames processed: ${frames:-?}, of which without the odometry (vision only): ${vision_only:-?}"
echo "drops (pipeline queues): $drops"
echo "latency p99: exposure -> pose ${p99_exposure:-?} ms, receive -> pose ${p99_receive:-?} ms"
# Per block of the run (image time from the first frame): frames, without odometry, arrival-to-pose p50/p99.
echo "per $((block_s / 60))-minute block: frames, without odometry, latency receive -> pose p50 and p99 (ms)"
awk -F, -v block="$block_s" '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  { if (t0 == "") t0 = $col["t_s"]; print int(($col["t_s"] - t0) / block), ($col["odometry"] == "\"ok\"" ? 0 : 1), $col["receive_to_pose_ms"] }
' "$work/vo-out/frames.csv" | sort -k1,1n -k3,3g | awk '
  function report() { if (n) printf "  block %d: %d frames, %d without odometry, p50 %.1f, p99 %.1f\n", b, n, off, v[int(0.5 * (n - 1)) + 1], v[int(0.99 * (n - 1)) + 1] }
  $1 != b || NR == 1 { report(); b = $1; n = 0; off = 0 }
  { v[++n] = $3; off += $2 }
  END { report() }'
echo "RSS samples: $work/rss.txt; logs: $work/"
exit "$vo_rc"
