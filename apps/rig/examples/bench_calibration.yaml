%YAML:1.0
---
# The simulated world's rectified pair (mocks/sim RigConfig defaults): x_right = R x_left + T.
image_width: 640
image_height: 480
K1: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0]
D1: !!opencv-matrix
  rows: 1
  cols: 5
  dt: d
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
K2: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0]
D2: !!opencv-matrix
  rows: 1
  cols: 5
  dt: d
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
R: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
T: !!opencv-matrix
  rows: 3
  cols: 1
  dt: d
  data: [-0.3, 0.0, 0.0]
