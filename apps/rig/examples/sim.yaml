# The built-in simulated world (mocks/sim): stereo pairs rendered in process, wheel samples from the
# simulated encoder DSP put on a mock CAN bus. No hardware, no files.
name: sim-track20

source:
  kind: sim
  scenario: track20      # track20, loop, stop or slip
  seed: 1
  coverage: 0.1          # share of the left image covered by moving disturbers (0..1)
  width: 640
  height: 480
  frame_rate_hz: 10
  # The cameras on a panning pan/tilt unit instead of fixed ones (ravon-vo follows it):
  # head: {profile: sinusoid, pan_amplitude_deg: 30, pan_frequency_hz: 0.2}

# The simulated world has its own calibration and camera mounting: no calibration or extrinsics here.

can:
  backend: mock          # the simulated DSP's frames
  bitrate: 500000

# The simulated vehicle drives with this geometry (its DSP and the odometry agree by construction).
wheels:
  mode: four_wheel
  wheel_radius_m: 0.32
  ticks_per_revolution: 2048
  wheelbase_m: 1.6
  track_m: 1.2

time:
  camera_latency_ms: 4.0   # the simulated camera link's constant latency
  dsp_latency_ms: 1.5      # the simulated DSP link's constant latency
  ptu_latency_ms: 1.0      # the simulated pan/tilt unit's
  pairing_wait_ms: 50

vo:
  ransac:
    hypotheses: 256
    seed: 42

filter:
  gate_sigmas: 3.0
  min_gate_px: 1.0
