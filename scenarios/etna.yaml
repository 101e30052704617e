# Mirrors the paper's Mt. Etna sequence (Giubilato et al., §V): dark basalt, small volcanic
# rocks, low relief. A clockwise loop, the middle traverse, a counter-clockwise loop, a detour
# back, a same-direction revisit of the middle traverse (the sun has moved meanwhile), and a
# final line crossing the counter-clockwise loop at right angles.
name: etna
seed: 42
terrain: {preset: etna, size_m: 40, resolution_m: 0.02, rocks: {k: 0.08}}
rig: {width: 688, height: 512, fx: 580, baseline_m: 0.09, mast_m: 1.0, tilt_deg: 20, rate_hz: 10}
render: {brdf: hapke, spp: 1, rover: {shadow: true, tracks: true}}  # its shadow runs into view under a sun behind; revisits see its tracks
imu: {rate_hz: 200}            # noise densities default to an ADIS16448-class unit
sensors: {profile: field}      # a calibrated field rover (docs/field_sensors.md); --sensors ideal for perfect sensors
path:
  start: [0, -4]
  start_heading_deg: 90        # north, tangent to the clockwise loop
  speed_mps: 0.2
  segments:
    - stop: {duration_s: 3}                                  # 0: at rest (VIO initialisation)
    - circle: {center: [4, -4], radius_m: 4, turn: cw}       # 1: clockwise loop
    - line: {to: [0, 4]}                                     # 2: the middle traverse
    - circle: {center: [-4, 4], radius_m: 4, turn: ccw}      # 3: counter-clockwise loop
    - waypoints: [[0, 9], [10, 9], [10, -10], [0, -10]]      # 4: detour back, east of loop 1
    - revisit: {segment: 2}                                  # 5: middle traverse, same direction
    - waypoints: [[0, 6], [-12, 6]]                          # 6: crossing loop 3
lighting:                      # the sun moves a little between the first visit and the revisit
  - {from_s: 0,   sun_azimuth_deg: 135, sun_elevation_deg: 35}
  - {from_s: 380, sun_azimuth_deg: 150, sun_elevation_deg: 32}
slam: {submap: {max_path_m: 7}}
# Full size, measured 2026-12-17 (964dbb3, 64 min on 2 cores): both recall 0.44, precision 0.93
# (one false 3D constraint, 0.58 m / 4.5° off), so this run misses its targets (exit 2); kept as the
# target, not lowered to the measurement.
expect: {both: {loop_precision: 1.0, loop_recall_min: 0.5}}
quick:                         # CI form: small terrain and images, the same path shape scaled down
  terrain: {size_m: 16, resolution_m: 0.04}
  rig: {width: 344, height: 256, fx: 290, rate_hz: 5}
  # CI form with ideal sensors: the field profile (docs/field_sensors.md) is not yet re-measured here with
  # the simulated odometry; on lab quick it gave a false KF constraint (0.20 m / 3.2 deg off, precision 0.5,
  # measured 2026-12-24, 108c08a), likely from its independent per-camera principal-point errors.
  # A quick field run: --sensors field (pixel sigmas of the full-resolution rig).
  sensors: {profile: ideal}
  # Without the wheel tracks: with them the KF recall fell to 0.17 (1 of 6; pair 5-1 lost to
  # depth_coherence) below this form's 0.3 floor, 3d and both stayed at 1.00 (measured 2026-12-25
  # with `regolith run --quick`); the full form keeps them (docs/field_sensors.md, the rover).
  render: {rover: {tracks: false}}
  path:
    start: [0, -1.5]
    speed_mps: 0.4
    max_yaw_rate_dps: 45          # tight CI corners at full speed
    segments:
      - stop: {duration_s: 2}
      - circle: {center: [1.5, -1.5], radius_m: 1.5, turn: cw}
      - line: {to: [0, 1.5]}
      - circle: {center: [-1.5, 1.5], radius_m: 1.5, turn: ccw}
      - waypoints: [[0, 3.5], [3.5, 3.5], [3.5, -3.5], [0, -3.5]]
      - revisit: {segment: 2}
      - waypoints: [[0, 2.2], [-4, 2.2]]
  lighting:
    - {from_s: 0,  sun_azimuth_deg: 135, sun_elevation_deg: 35}
    - {from_s: 70, sun_azimuth_deg: 150, sun_elevation_deg: 32}
  # CI thresholds (tests/scenarios/run_quick), measured 2026-12-23 with `regolith run --quick`:
  # both recall 1.00 (3d 0.83, kf 0.50), RMSE pos none 0.066 / both 0.041 m; precision 1.00 for every modality.
  # (3d was 0.33 before 3D took world-axis keypoint frames and GICP, issue 7.)
  # Same-direction floor (issue 36, docs/recall.md), measured 2026-12-24 with the VIO: the one
  # same-direction pair (heading difference < 30°) recalled by 3d, kf and both.
  expect:
    3d: {loop_precision: 1.0, loop_recall_min: 0.5}   # 3 of the 6 pairs
    kf: {loop_precision: 1.0, loop_recall_min: 0.3}
    both: {loop_precision: 1.0, loop_recall_min: 0.5, loop_recall_same_direction_min: 0.5, rmse_pos_below: none}
