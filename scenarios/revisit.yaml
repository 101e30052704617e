# The base of the two shipped sweeps (scenarios/sweeps/): a 10 m traverse over etna-like ground,
# a detour back behind its start, and the traverse driven again. The sweeps change the second
# pass: its sun (lighting pass 1, from 100 s, during the detour) and the angle at which it
# crosses the first traverse (path segment 2, `cross_angle_deg`: 180 retraces it in reverse).
name: revisit
seed: 21
terrain: {preset: etna, size_m: 30, resolution_m: 0.02}
rig: {rate_hz: 10}
imu: {rate_hz: 200}
path:
  start: [-5, 0]
  start_heading_deg: 0
  speed_mps: 0.2
  segments:
    - line: {to: [5, 0]}                                      # 0: the traverse
    - waypoints: [[7, 0], [7, 4], [-7, 4], [-7, 0]]           # 1: detour back behind the start
    - revisit: {segment: 0}                                   # 2: the traverse again, same direction
lighting:
  - {from_s: 0,   sun_azimuth_deg: 135, sun_elevation_deg: 35}
  - {from_s: 100, sun_azimuth_deg: 135, sun_elevation_deg: 35}   # the revisit's sun
slam: {submap: {max_path_m: 7}}
quick:
  terrain: {size_m: 14, resolution_m: 0.04}
  rig: {width: 344, height: 256, fx: 290, rate_hz: 5}
  path:
    start: [-2, 0]
    speed_mps: 0.4
    max_yaw_rate_dps: 45          # tight CI corners at full speed
    segments:
      - line: {to: [2, 0]}
      - waypoints: [[3, 0], [3, 2], [-3, 2], [-3, 0]]
      - revisit: {segment: 0}
  lighting:
    - {from_s: 0,  sun_azimuth_deg: 135, sun_elevation_deg: 35}
    - {from_s: 20, sun_azimuth_deg: 135, sun_elevation_deg: 35}
