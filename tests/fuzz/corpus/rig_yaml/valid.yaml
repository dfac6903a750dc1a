cameras:
  - serial: LEFT
    rate: 30
  - serial: RIGHT
wheels:
  radii: [0.3, 0.3]
