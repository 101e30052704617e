# The README demo: a straight 16 m drive over etna terrain, starting at rest.
name: demo_drive
seed: 42
terrain: {preset: etna, size_m: 40, resolution_m: 0.02}
rig: {rate_hz: 10}
imu: {rate_hz: 200}
path:
  start: [-8, 0]
  start_heading_deg: 0
  speed_mps: 0.2
  segments:
    - stop: {duration_s: 3}
    - line: {to: [8, 0]}
lighting: [{from_s: 0, sun_azimuth_deg: 135, sun_elevation_deg: 35}]
quick:
  terrain: {size_m: 16, resolution_m: 0.04}
  rig: {width: 344, height: 256, fx: 290, rate_hz: 5}
  path:
    start: [-4, 0]
    segments:
      - stop: {duration_s: 2}
      - line: {to: [4, 0]}
  max_duration_s: 20
