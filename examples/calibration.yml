%YAML:1.0
---
# An endoscope calibration as `toolsight calibrate` writes it (docs/CALIBRATION.md):
# 640x480, OpenCV's 5-coefficient distortion, and the scope's circular field of view.
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 520., 0., 319.5, 0., 520., 239.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.21, 0.05, 0., 0., 0. ]
fov_center: [ 319.5, 239.5 ]
fov_radius: 236.
rms: 0.18
views: 15
