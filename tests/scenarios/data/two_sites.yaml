# Scenario-test fixture: two sites 17 m apart (more than twice the 2 m loop radius plus the 6 m
# stereo range, so their clouds cannot overlap). Site A is looped, the rover drives to site B,
# loops it, and returns to loop A again in the same direction. Submaps of B never overlap A;
# the second loop of A revisits the first.
name: two_sites
seed: 7
terrain: {preset: etna, size_m: 28, resolution_m: 0.04}
rig: {width: 344, height: 256, fx: 290, rate_hz: 2}
render: {brdf: lambert, spp: 1}
imu: {rate_hz: 100}
path:
  start: [-8.5, -2]
  start_heading_deg: 0
  speed_mps: 0.5
  segments:
    - stop: {duration_s: 1}
    - circle: {center: [-8.5, 0], radius_m: 2, turn: ccw}   # 1: site A
    - line: {to: [8.5, -2]}                                 # 2: transit
    - circle: {center: [8.5, 0], radius_m: 2, turn: ccw}    # 3: site B
    - line: {to: [-8.5, -2]}                                # 4: transit back
    - revisit: {segment: 1}                                 # 5: site A again
lighting: [{from_s: 0, sun_azimuth_deg: 135, sun_elevation_deg: 40}]
slam: {submap: {max_path_m: 3}}
