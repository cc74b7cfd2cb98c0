# Base of the bifurcation diagrams (Figs 3-5): the distance axis and the bands of the paper's claims.
extends: _heading_laws.yaml
analysis:
  type: heading_bifurcation
  # 0.10 ... 1.50 m (Fig 5's "from 20 cm to 10 cm" sets the near end) in 1 mm steps; 1024 headings per
  # distance before brentq refinement (close pairs inside a cell are found by the finder's rescue step);
  # thresholds refined by bisection on the counts to 1 um.
  distances: {d_min: 0.1, d_max: 1.5, step: 0.001}
  n_grid: 1024
  # Counts are taken strictly inside each band. The paper's distances (65, 20, 10 cm) are multiples of
  # 5 cm, so each stands for +-2.5 cm: the bands keep that margin around 65 and 20 cm, and a regime
  # claim holds only if the measured transition lies within 2.5 cm of the paper's.
  bands:
    - {name: beyond_67cm, d_min: 0.675, d_max: 1.501}
    - {name: from_62_to_22cm, d_min: 0.225, d_max: 0.625}
    - {name: from_17_to_10cm, d_min: 0.099, d_max: 0.175}
    - {name: everywhere, d_min: 0.0, d_max: 10.0}
