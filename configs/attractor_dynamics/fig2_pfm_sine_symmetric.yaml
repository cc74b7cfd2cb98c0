# The Fig-2 scene for PFM eq 15 from the exact symmetric start without a stochastic force: the one case
# in which the PFM robot stops in front of the obstacle (compare fig2_pfm_sine.yaml, 20 perturbed runs).
extends: _fig2_scene.yaml
description: PFM eq 15 + eq 27 as printed, exact symmetric start, no stochastic force (the only trapped case).
controller:
  terms:
    - {type: pfm_heading, name: heading, law: sine, k: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
    # eq 27 as printed (v may turn negative): with v >= 0 the robot stops where F reverses with the heading
    # on eq 15's repeller, and round-off alone turns it around (measured: it then ends 9.7 cm from the target)
    - {type: pfm_speed, name: speed, kd: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
expect:
  - {kind: check, figure: fig2_comparison, metric: final_goal_error, op: ge, value: 1.0,
     claim: "Exact symmetry, no noise: PFM eq 15 stays on the line and stops in front of the obstacle",
     note: "On the symmetry line F has no lateral component, so eq 15 never turns: the robot stops at the critical point of U in front of the pole (a saddle of U, khatib_critical_points). Measured: it stops at x = -0.485 m (1.985 m from the target) after backing away at down to v = -1.52 m/s, outside eq 26's v > 0. Shown to document that the trap needs exact symmetry and a reversing robot; fig2_pfm_sine.yaml is the fair test."}
  - {kind: check, figure: fig2_comparison, metric: state_max.y, op: le, value: 1.0e-9,
     claim: "Exact symmetry, no noise: PFM eq 15 never leaves the symmetry line",
     note: "Symmetry of eqs 6-7 and 15 on the line y = 0."}
