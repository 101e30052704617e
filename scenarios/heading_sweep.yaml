# Recall vs. viewpoint change (paper's heading experiment): a 10 m traverse, a detour back, and
# the traverse revisited with the body (and so the cameras) yawed by 0°…180° against the path.
name: heading_sweep
seed: 23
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
    - revisit: {segment: 0, heading_offset_deg: 0}            # 2: revisit, heading swept
lighting: [{from_s: 0, sun_azimuth_deg: 135, sun_elevation_deg: 35}]
sweep: {key: path.segments.2.revisit.heading_offset_deg, values: [0, 30, 60, 90, 120, 150, 180]}
slam: {submap: {max_path_m: 7}}
expect: {3d: {loop_recall_min_at_offset_0: 0.8}}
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
      - revisit: {segment: 0, heading_offset_deg: 0}
  sweep: {values: [0, 90, 180]}
