# Vocabulary training drive (data/vocabulary/README.md): preset lunar with seed 901, a seed no
# shipped scenario uses, so the default vocabulary never sees a test scene. A circle and a
# figure through its centre give many headings; one image every two seconds.
name: vocab_train_lunar
seed: 901
terrain: {preset: lunar, size_m: 24, resolution_m: 0.02}
rig: {width: 688, height: 512, fx: 580, rate_hz: 0.5}
imu: {rate_hz: 200}
path:
  start: [0, -5]
  start_heading_deg: 0
  speed_mps: 0.3
  segments:
    - circle: {center: [0, 0], radius_m: 5, turn: ccw}
    - waypoints: [[0, 5], [-5, 0], [5, 0]]
lighting: [{from_s: 0, sun_azimuth_deg: 135, sun_elevation_deg: 30}]
