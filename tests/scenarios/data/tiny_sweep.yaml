# Two points of a tiny revisit: the GNU parallel / aggregate equality test (test_sweep_cli).
name: tiny_sweep
base: tiny_revisit.yaml
grid:
  lighting.revisit.sun_azimuth_delta_deg: [0, 90]
timeout_s: 300
