# Recall vs. viewpoint change (the paper's heading experiment): the revisit of
# scenarios/revisit.yaml crosses the first traverse at its midpoint at 0°…180° (180° retraces
# it in reverse), over three terrain seeds. `regolith sweep scenarios/sweeps/heading_sweep.yaml`.
name: heading_sweep
base: ../revisit.yaml
grid:
  path.revisit.heading_delta_deg: [0, 30, 60, 90, 120, 150, 180]
seeds: [21, 22, 23]
timeout_s: 7200
quick:                  # the base's quick form (small scenes), the same grid: ~25 min on 2 cores
  timeout_s: 1200
