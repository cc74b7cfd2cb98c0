# Robustness over the one free choice that shapes the encounter most: obstacle 2's heading (not given).
# Headings that keep obstacle 2 out of the safe zone (its line passes > 3.1 m from the goal: heading
# <= 3.6 deg or >= 28.2 deg; the paper assumes obstacles never enter the safe zone, eq 27): -10, 0, 30,
# 40, 50 deg at 0.75 m/s (the scenario has 35). Everything else as in _scene.yaml.
# Measured: every heading reaches the goal without collision; closest approach to an obstacle boundary
# 0.19 m (at 30 deg, to obstacle 2; 1.3-3.1 m at -10 and 0 deg, 0.73-0.77 m at 40 and 50 deg).
extends: _scene.yaml
name: harmonic_smc/heading_sweep
description: "Obstacle 2 heading -10..50 deg (outside the safe zone): reached, no collision."
sweep:
  zip:
    obstacles[1].motion.velocity_xy[0]: [0.738605814759156, 0.75, 0.649519052838329, 0.5745333323392335, 0.48209070726490455]
    obstacles[1].motion.velocity_xy[1]: [-0.13023613325019776, 0.0, 0.37499999999999994, 0.48209070726490444, 0.5745333323392335]
  save_timeseries: false
expect:
  - {metric: reached, op: eq, value: true, over: all,
     claim: "for every obstacle-2 heading (outside the safe zone) the robot reaches the goal"}
  - {metric: collided, op: eq, value: false, over: all,
     claim: "for every obstacle-2 heading the robot never enters an obstacle"}
  - {metric: min_clearance, op: ge, value: 0.1, over: min,
     claim: "over the heading sweep the robot point keeps >= 0.1 m from every obstacle boundary"}
