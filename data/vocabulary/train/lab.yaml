# Vocabulary training drive (data/vocabulary/README.md): preset lab with seed 904, a seed no
# shipped scenario uses, so the default vocabulary never sees a test scene. A circle and a
# figure through its centre give many headings; one image every two seconds.
name: vocab_train_lab
seed: 904
terrain: {preset: lab, size_m: 14, resolution_m: 0.02}
rig: {width: 688, height: 512, fx: 580, rate_hz: 0.5}
imu: {rate_hz: 200}
path:
  start: [0, -3]
  start_heading_deg: 0
  speed_mps: 0.3
  segments:
    - circle: {center: [0, 0], radius_m: 3, turn: ccw}
    - waypoints: [[0, 3], [-3, 0], [3, 0]]
lighting: [{from_s: 0, sun_azimuth_deg: 60, sun_elevation_deg: 50}]
