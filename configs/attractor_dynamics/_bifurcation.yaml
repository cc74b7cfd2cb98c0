# Base of the bifurcation diagrams (Figs 3-5): the distance axis and the bands of the paper's claims.
extends: _heading_laws.yaml
analysis:
  type: heading_bifurcation
  # 0.10 ... 1.50 m (Fig 5's "from 20 cm to 10 cm" sets the near end) in 1 mm steps: the resolution the
  # pitchfork claim is checked at; 2048 headings per distance before brentq refinement.
  distances: {d_min: 0.1, d_max: 1.5, step: 0.001}
  n_grid: 2048
  # Counts are taken strictly inside each band (the thresholds themselves are degenerate points).
  bands:
    - {name: beyond_65cm, d_min: 0.65, d_max: 1.5}
    - {name: from_65_to_20cm, d_min: 0.2, d_max: 0.65}
    - {name: from_20_to_10cm, d_min: 0.1, d_max: 0.2}
    - {name: everywhere, d_min: 0.0, d_max: 10.0}
