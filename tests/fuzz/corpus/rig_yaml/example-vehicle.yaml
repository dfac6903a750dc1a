# Template for the vehicle: two GigE Vision cameras on a shared hardware trigger, SocketCAN to the encoder
# DSP, chrony keeping the computers' clocks in step.
# EVERY VALUE MARKED "PLACEHOLDER" MUST BE REPLACED with the vehicle's own before use.
name: ravon-vehicle

source:
  kind: gige

cameras:
  left:
    id: "PLACEHOLDER-LEFT-SERIAL"    # PLACEHOLDER: the left camera's serial (ravon-devices --cameras)
    pixel_format: Mono8
    trigger: Line1                   # both cameras on one trigger line
    auto_exposure: true
    auto_gain: false
    gain: 0
    packet_size: 8192                # jumbo frames on the camera network
  right:
    id: "PLACEHOLDER-RIGHT-SERIAL"   # PLACEHOLDER: the right camera's serial
    pixel_format: Mono8
    trigger: Line1
    auto_exposure: true
    auto_gain: false
    gain: 0
    packet_size: 8192
  transport:
    buffers_per_camera: 8
    frame_timeout_ms: 1000
    reconnect_backoff_min_ms: 100
    reconnect_backoff_max_ms: 2000
  pairing:
    clock: device                    # triggered pair: the camera stamps of one trigger agree
    tolerance_ms: 2

calibration:
  format: opencv
  path: calibration/stereo.yaml      # PLACEHOLDER: the pair's stereoCalibrate output

extrinsics:
  vehicle_from_camera:               # PLACEHOLDER: measured mounting of the left camera
    translation_m: [0.9, 0.15, 1.4]
    roll_deg: 0
    pitch_deg: 8                     # positive looks down
    yaw_deg: 0

can:
  backend: socketcan
  interface: can0                    # bit rate: ip link set can0 type can bitrate 500000

# RAVON-like four-wheel steering.
wheels:
  mode: four_wheel
  wheel_radius_m: 0.3                # PLACEHOLDER: measured rolling radius
  ticks_per_revolution: 1024         # PLACEHOLDER: the encoders' ticks per wheel revolution
  wheelbase_m: 1.2
  track_m: 0.9

time:
  camera_latency_ms: 2.0             # PLACEHOLDER: calibrated per camera link (see timesync)
  dsp_latency_ms: 1.0                # PLACEHOLDER: calibrated per CAN link
  pairing_wait_ms: 50
  ntp:
    max_error_ms: 10                 # 2-10 ms on a small switched network
    max_update_age_s: 60
    host: 127.0.0.1
    port: 323
