# The trap scene (_trap_scene.yaml, _trap_comparison.yaml) with the PFM heading law eq 14 and the eq-27
# speed (v >= 0) on the heading robot, the same terms as fig2_pfm_linear.yaml, over the same 20 perturbed
# starts as trap_nlad.yaml.
extends: _trap_comparison.yaml
description: PFM heading law eq 14 + eq-27 speed (v >= 0) + stochastic force in the two-disc trap scene.
controller:
  terms:
    - {type: pfm_heading, name: heading, law: linear, k: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    - {type: pfm_speed, name: speed, kd: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2, min_speed: 0.0,
       brake_time: 0.005}
expect:
  - {kind: finding, figure: trap_comparison, metric: final_goal_error, op: ge, value: 1.0, over: rate, max_rate: 0.0,
     quote: "However, the summation of the contributions from target and obstacles, may result in a minimum other than the target's position.",
     claim: "Trap scene: PFM eq 14 + eq 27 on the heading robot is trapped in none of the 20 perturbed runs",
     note: "U has a true minimum here (trap_critical_points) and the point mass of eqs 9-10 stops there in 16/20 runs, but the heading robot does not follow the gradient flow: it reaches the notch at x ~ -0.33 m with its speed, brakes to v = 0 (eq 27 kept v >= 0), eq 14 turns it at rate k to psi_F, which points back and to one side near the notch (a jump at psi_F + pi), and eq 27 accelerates it along psi_F round a disc. Reached 20/20 in 10.1-10.7 s. Eqs 14-15 + 27 are not eqs 9-10: a kinematic robot that turns on the spot before moving has no sink at the minimum."}
  - {kind: paper, figure: trap_comparison, metric: min_clearance, op: gt, value: 0.25, over: rate, min_rate: 1.0,
     quote: "U_r(x) should tend to infinity as the robot approaches the obstacles' surface.",
     claim: "Trap scene: the PFM eq-14 robot keeps its rim more than 5 cm from both discs (centre clearance > R + 0.05 m)",
     note: "Measured 0.275-0.284 m."}
  - {kind: check, figure: trap_comparison, metric: term_peak_control.heading, op: le, value: 3.14159266, over: all,
     claim: "Eq 14 on the circle turns at most k pi = 3.1416 rad/s (|wrap(phi - psi_F)| <= pi)",
     note: "By construction of the wrapped law (pfnav's reading of eq 14 on the circle; the paper writes phi on the line). Measured <= 3.065 rad/s; with the difference unwrapped (ablation unwrapped_difference) phi winds up and the rate reaches 4.8 rad/s, the robot spinning in place at 3-8 m/s in front of the gap."}
