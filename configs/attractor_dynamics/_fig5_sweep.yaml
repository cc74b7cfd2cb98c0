# Base of the Fig-5 robustness sweeps: the bifurcation analysis of fig5_nlad.yaml at every point of a
# documented range of one value the paper does not give, others at their defaults (_heading_laws.yaml).
# Per point (one sweep.csv row, its bifurcation.csv in runs/<i>/): the regime sequence, the refined
# transition distances, the supercritical test and the back attractor. Grid: 5 mm steps from 0.10 to
# 1.50 m, 512 headings (the thresholds are still refined to 1 um by bisection; a regime narrower than
# 5 mm could be missed). Rates: fractions of sweep points with 95 % Wilson intervals; "near the paper" =
# within its 2.5 cm precision (the paper's distances are multiples of 5 cm).
extends: _bifurcation.yaml
analysis:
  heading: {law: nlad}
  distances: {d_min: 0.1, d_max: 1.5, step: 0.005}
  n_grid: 512
