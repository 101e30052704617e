# Recall vs. sun elevation: the revisit of scenarios/revisit.yaml driven under the same azimuth
# but a sun at 10°…60° (the first pass at 35°), over three terrain seeds; low suns cast the long
# shadows that change a keyframe's appearance most.
name: sun_elevation_sweep
base: ../revisit.yaml
grid:
  lighting.revisit.sun_elevation_deg: [10, 20, 35, 60]
seeds: [21, 22, 23]
timeout_s: 7200
quick:                  # the base's quick form (small scenes), the same grid
  timeout_s: 1200
