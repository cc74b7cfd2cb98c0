# Base of the Fig-5 robustness sweeps: the bifurcation analysis of fig5_nlad.yaml at every point of a
# documented range of one value the paper does not give, others at their defaults (_heading_laws.yaml).
# Per point (runs/<i>/, one sweep.csv row): the regime sequence, the refined transition distances, the
# supercritical test and the back attractor. Grid: 5 mm steps from 0.10 to 1.50 m, 512 headings (the
# thresholds are still refined to 1 um by bisection; a regime narrower than 5 mm could be missed).
# Interim form: `heading_bifurcation_sweep` loops over `points` itself (paths inside `analysis`); once
# the engine sweeps analysis kinds, the same points become a top-level `sweep:` over a heading_bifurcation.
# Rates: fractions of points with 95 % Wilson intervals; "near the paper" = within its 2.5 cm precision.
extends: _bifurcation.yaml
analysis:
  type: heading_bifurcation_sweep
  heading: {law: nlad}
  distances: {d_min: 0.1, d_max: 1.5, step: 0.005}
  n_grid: 512
  paper: {upper: 0.65, lower: 0.20, tolerance: 0.025}
