# Recall vs. sun change (the paper's lighting experiment): the revisit of scenarios/revisit.yaml
# driven under a sun whose azimuth is shifted by 0°…180° from the first pass, over three terrain
# seeds. `regolith sweep scenarios/sweeps/sun_sweep.yaml --out OUT [--quick]`.
name: sun_sweep
base: ../revisit.yaml
grid:
  lighting.revisit.sun_azimuth_delta_deg: [0, 30, 60, 90, 120, 150, 180]
seeds: [21, 22, 23]
timeout_s: 7200
quick:                  # the base's quick form (small scenes), the same grid: ~5 min on 2 cores (--jobs 2, 2026-12-24)
  timeout_s: 1200
