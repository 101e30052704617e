# The CI form of scenarios/sweeps/sun_sweep.yaml: three sun shifts on one seed, the base's quick
# form (run with --quick). test_sweep_cli checks its recall and precision.
name: sun_sweep_ci
base: ../../../scenarios/revisit.yaml
grid:
  lighting.revisit.sun_azimuth_delta_deg: [0, 90, 180]
seeds: [21]
timeout_s: 1200
quick: {}
