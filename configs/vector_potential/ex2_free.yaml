# Fig 6: the path of the gripper in free space (u_l = 0): joint PD only, no steering control.
extends: _ex2_base.yaml
description: Polar arm, joint PD only; the free path to the target crosses the rectangle.
# The run is also integrated independently (pfnav/analysis/eq20_reference.py: eq 20 and the PD written out,
# scipy's DOP853 at rtol 1e-11) and compared sample by sample: the plant's inertia, Coriolis and centrifugal
# terms are visible to a claim (issue 19 item 3).
analysis:
  type: eq20_reference
  term: goal
figures:
  - type: workspace_path
    id: fig6
    caption: "Figure-6 Robot path in the free space."
    extent: [-0.5, 6.8, -0.6, 2.6]   # the paper's view of the workspace (the rectangle and the start)
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # Both Fig 6 statements hold by construction (issue 19 item 5): the target was chosen so that the free
  # path crosses the rectangle, and a joint PD with kp, kd > 0 on eq 20 (no gravity) converges for any
  # target (Lyapunov: V = T + kp |q - q_d|^2 / 2, V' = -kd |q'|^2, LaSalle). So they are checks.
  - kind: check
    metric: min_clearance
    op: lt
    value: 0.0
    quote: "In Figure-7 a rectangular obstacle occupying the region (0.6 <= x <= 6, 0.8 <= y <= 1.2) is placed in the path of the arm."
    claim: "Fig 6: the free path crosses the rectangle (the target is behind it)"
    note: "The target (not given by the paper) was chosen so that the free path crosses: true by construction."
    figure: fig6
  - kind: check
    metric: reached
    op: eq
    value: true
    quote: "u_g properly controls the robot in the obstacle-free space, and drives the motion to the desired target."
    claim: "Fig 6: in free space the PD drives the gripper to the target"
    note: "A joint PD with positive gains on eq 20 converges to any target (Lyapunov + LaSalle): by construction."
    figure: fig6
  # eq 20 seen by a claim: the fixed-step RK4 run against scipy's DOP853 (rtol 1e-11) on eq 20 written out
  # (pfnav/analysis/eq20_reference.py). RK4's global error is O(dt^4): 2.9e-9 m at dt = 0.02 and 4.8e-8 m
  # at dt = 0.04 (x 16.8, fourth order) when the tolerance was set; 1 micrometre allows ~350x that and is
  # far below what any wrong term of eq 20 does to the path (Coriolis omitted 0.14 m, printed without r'
  # 0.71 m, its sign flipped 0.26 m, centrifugal omitted 0.037 m, M instead of M r^2 0.57 m).
  - kind: check
    metric: eq20_reference.max_deviation
    op: le
    value: 1.0e-6
    claim: "Fig 6: the simulated free path is eq 20's (within 1 um of an independent solve_ivp integration)"
    quote: "u_g properly controls the robot in the obstacle-free space, and drives the motion to the desired target."
    note: "Sample-by-sample distance between the run's gripper path and an independent DOP853 integration of
      eq 20 with 2 M r r' theta' and -M r theta'^2 (RK4 at dt 0.02: O(dt^4) error, ~3e-9 m). Kills every
      polar_arm ablation (coriolis, coriolis_printed, coriolis_sign, centrifugal, inertia)."
    figure: fig6
