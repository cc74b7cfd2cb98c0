# Robustness over the one free choice that shapes the encounter most: obstacle 2's heading (not given).
# Headings that keep obstacle 2 out of the safe zone (its line passes > 3.1 m from the goal: heading
# <= 3.6 deg or >= 28.2 deg; the paper assumes obstacles never enter the safe zone, eq 27): -10, 0, 30,
# 50 deg at 0.75 m/s (the scenario has 35; 40 deg behaved like 50 deg: 0.65 m, left out to keep the
# paper test near 30 s). Everything else as in _scene.yaml.
# Measured (dt = 5 ms; the same at 2.5 ms): every heading reaches the goal; at 30 deg the robot GRAZES
# obstacle 2 (min distance to its boundary -0.02 m: a collision), at the other three it keeps >= 0.76 m.
# So the method is not collision-free for every heading of obstacle 2: the claims record 1 collision in
# 4 headings (a regression to more fails them). At 30 deg the outcome is also sensitive to numerical
# details (an earlier variant of the phi_d' difference, with the obstacle velocity re-differenced at
# t +- 1e-4 s, passed at +0.19 m).
extends: _scene.yaml
name: harmonic_smc/heading_sweep
description: "Obstacle 2 heading -10..50 deg (outside the safe zone): reached at all, a graze at 30 deg."
sweep:
  zip:
    obstacles[1].motion.velocity_xy[0]: [0.738605814759156, 0.75, 0.649519052838329, 0.48209070726490455]
    obstacles[1].motion.velocity_xy[1]: [-0.13023613325019776, 0.0, 0.37499999999999994, 0.5745333323392335]
  save_timeseries: false
expect:
  - {metric: reached, op: eq, value: true, over: all,
     claim: "for every obstacle-2 heading (outside the safe zone) the robot reaches the goal"}
  - {metric: collided, op: le, value: 0.25, over: mean,
     claim: "NOT collision-free at every heading: the robot collides at 1 of 4 headings (30 deg, grazing obstacle 2 by 2 cm)"}
  - {metric: collided, op: eq, value: false, over: any,
     claim: "(and misses both obstacles at the other headings)"}
