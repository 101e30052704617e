# docs/images/wheel_tracks_etna.png: the left image at t = 127.0 s of `regolith simulate` on this file
name: tracks_demo
seed: 7
terrain: {preset: etna, size_m: 12, resolution_m: 0.02}
rig: {width: 688, height: 512, fx: 580, rate_hz: 2}
render: {rover: {shadow: true, tracks: true}}
lighting: [{from_s: 0, sun_azimuth_deg: 200, sun_elevation_deg: 30}]
path:
  start: [-3, 0]
  start_heading_deg: 90
  speed_mps: 0.3
  segments:
    - line: {to: [2, 0]}
    - waypoints: [[3, 1], [2, 1.2], [-3, 0.6]]
