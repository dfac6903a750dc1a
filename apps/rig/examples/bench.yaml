# Hardware-in-the-loop bench: the real drivers against devices the project serves on this computer.
#  - Two fake GigE Vision cameras on loopback, serving the simulated world, and the world's encoder DSP
#    in step with them on an SLCAN adapter emulated on a pty (no kernel CAN needed) linked at can.device:
#      sudo ip addr add 127.0.0.2/8 dev lo; sudo ip addr add 127.0.0.3/8 dev lo
#      ravon-fake-stereo --source sim --left-address 127.0.0.2 --right-address 127.0.0.3 \
#        --dsp-pty /tmp/ravon-bench-slcan
#  - To play a recording out to the bench instead (its images and its CAN frames with their timing):
#      ravon-replay RECORDING --bench --slcan-pty /tmp/ravon-bench-slcan
name: bench-loopback

source:
  kind: gige

cameras:
  left:
    id: 127.0.0.2          # serial, Aravis device id, user name or IP address
    pixel_format: Mono8
    rate_hz: 10            # free-running; give `trigger: Line1` instead for a triggered pair
  right:
    id: 127.0.0.3
    pixel_format: Mono8
    rate_hz: 10
  transport:
    loopback: true         # packet socket off, socket buffer auto: nearly every packet is lost otherwise
    frame_timeout_ms: 1000
  pairing:
    clock: device          # fake cameras of one process share a clock
    tolerance_ms: 2

# The simulated world's camera (640x480, f = 500 px, 0.3 m baseline), as OpenCV's stereo YAML.
calibration:
  format: opencv
  path: bench_calibration.yaml   # relative paths resolve against this file's folder

# The simulated camera: 0.5 m ahead of the vehicle origin, 0.15 m left (half the baseline), 1.5 m up,
# pitched down 0.1 rad.
extrinsics:
  vehicle_from_camera:
    translation_m: [0.5, 0.15, 1.5]
    roll_deg: 0
    pitch_deg: 5.729578     # positive looks down
    yaw_deg: 0
# With the cameras on the simulated pan/tilt unit (ravon-fake-stereo ... --head-profile sinusoid), its frames
# on the same adapter, give its chain instead of the extrinsics above (and time.ptu_latency_ms: 1.0):
# head:
#   vehicle_from_base: {translation_m: [0.5, 0, 1.38]}
#   pan_from_tilt_joint: {translation_m: [0, 0, 0.12]}
#   tilt_from_camera: {translation_m: [0, 0.15, 0], pitch_deg: 5.729578}

can:
  backend: slcan
  device: /tmp/ravon-bench-slcan
  bitrate: 500000

wheels:
  mode: four_wheel
  wheel_radius_m: 0.32
  ticks_per_revolution: 2048
  wheelbase_m: 1.6
  track_m: 1.2

time:
  camera_latency_ms: 4.0
  dsp_latency_ms: 1.5
  pairing_wait_ms: 50
