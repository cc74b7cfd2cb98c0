# Robustness to the parameter bounds (4): the scenario at the four corners m, J in {9, 11} kg, kg m^2
# (the scenario itself runs the nominal m = J = 10; monte_carlo.yaml draws m, J anywhere in [9, 11] together
# with the rest of the open scene). The controller's gains are the paper's at every point; only the true
# plant changes. One batch (m and J are batch fields of the plant). The stop rule is off (_scene.yaml): each
# point must be left at rest at the goal by the controller.
extends: _scene.yaml
name: harmonic_smc/mass_inertia_sweep
description: "m, J at the corners of [9, 11]^2: reached, no collision, at rest at the goal."
sweep:
  zip:
    plant.mass: [9.0, 9.0, 11.0, 11.0]
    plant.inertia: [9.0, 11.0, 9.0, 11.0]
  save_timeseries: false
expect:
  - {kind: paper, metric: reached, op: eq, value: true, over: all,
     quote: "The performances in simulation are satisfactory, putting into evidence the robustness of the control system with respect to external disturbances and parameter variations, as well as the ability of the reference trajectory to adapt to time-varying environments.",
     claim: "robust to parameter variations: at every corner of the bounds (4) the robot is within 2 cm of the goal at 50 s"}
  - {kind: paper, metric: collided, op: eq, value: false, over: all,
     quote: "The performances in simulation are satisfactory, putting into evidence the robustness of the control system with respect to external disturbances and parameter variations, as well as the ability of the reference trajectory to adapt to time-varying environments.",
     claim: "robust to parameter variations: the robot's disc touches no obstacle at any corner"}
  - {kind: paper, metric: final_state.vC, op: le, value: 0.01, over: max,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     note: "The stop is the terminal mode's (see scenario.yaml).",
     claim: "... and is at rest there (vC <= 0.01 m/s at 50 s, no stop rule) at every corner"}
  - {kind: paper, metric: final_state.vC, op: ge, value: -0.01, over: min,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "(vC >= -0.01 m/s: not reversing either)"}
  - {kind: paper, metric: settling_time, op: le, value: 40.0, over: max,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "at every corner the robot is within 0.24 m of the goal for good by 40 s"}
