name: blurred_turn
seed: 7
terrain: {preset: etna, size_m: 24}
path:
  start: [0, 0]
  start_heading_deg: 30
  max_yaw_rate_dps: 45
  max_yaw_accel_dps2: 60
  segments:
    - stop: {duration_s: 1}
    - turn_in_place: {angle_deg: 90}
lighting: [{from_s: 0, sun_azimuth_deg: 135, sun_elevation_deg: 12}]
