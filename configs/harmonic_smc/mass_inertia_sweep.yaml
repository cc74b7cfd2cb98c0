# Robustness to the parameter bounds (4): the scenario at the four corners m, J in {9, 11} kg, kg m^2
# and at the nominal m = J = 10 (the scenario itself runs m = 11, J = 9). The controller's gains are the
# paper's at every point; only the true plant changes. One batch (m and J are batch fields).
# Measured: reached in 27.6-35.4 s at every point, closest approach to an obstacle boundary 0.54 m
# (J = 9: 1.65 / 0.54 m, J = 11 and nominal: 3.0 / 1.0 m; the inertia decides the route, the mass hardly).
extends: _scene.yaml
name: harmonic_smc/mass_inertia_sweep
description: "m, J at the corners of [9, 11]^2 and nominal: reached, no collision."
sweep:
  zip:
    plant.mass: [9.0, 9.0, 11.0, 11.0, 10.0]
    plant.inertia: [9.0, 11.0, 9.0, 11.0, 10.0]
  save_timeseries: false
expect:
  - {metric: reached, op: eq, value: true, over: all,
     claim: "robust to parameter variations: the robot reaches the goal for m, J anywhere at the corners of the bounds (4)"}
  - {metric: collided, op: eq, value: false, over: all,
     claim: "robust to parameter variations: no collision at any corner of the bounds (4)"}
  - {metric: min_clearance, op: ge, value: 0.3, over: min,
     claim: "at every corner the robot point keeps >= 0.3 m (a robot body radius) from both obstacles"}
