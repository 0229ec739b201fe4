%YAML:1.0
---
# A stereo calibration in OpenCV FileStorage form (cv::stereoCalibrate's output): the raw
# intrinsics and distortion of both cameras and the right camera's pose in the left camera's
# frame (R, T; T in metres). The engine rectifies with cv::stereoRectify. For pre-rectified
# images give P1, P2 (3x4) and Q (4x4) instead. These numbers are an example, not a calibration.
image_width: 640
image_height: 480
K1: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 520.0, 0.0, 320.0, 0.0, 520.0, 240.0, 0.0, 0.0, 1.0 ]
D1: [ 0.0, 0.0, 0.0, 0.0, 0.0 ]
K2: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 520.0, 0.0, 320.0, 0.0, 520.0, 240.0, 0.0, 0.0, 1.0 ]
D2: [ 0.0, 0.0, 0.0, 0.0, 0.0 ]
R: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 ]
T: [ -0.12, 0.0, 0.0 ]
