# Not a paper figure: the Fig 9 controller (PPC + LAC + clamp, no normal damping; reading and gains of
# ex2_full.yaml) over the same 60 targets as ex2_targets_sweep.yaml (Fig 8's controller): does it still
# reach without penetrating, and is its path shakier than Fig 8's at the same target? (rows paired by index
# and target with ex2_targets_sweep).
extends: ex2_no_damping.yaml
description: Fig 9 controller, 60 random targets behind the rectangle; rates of reached, penetrated, shakier.
analysis: null       # a sweep reports the engine's metrics (motion.* is a single-run analysis)
sweep:
  random:
    n: 60
    seed: 3
    parameters:
      controller.goal[0]: {low: 1.0, high: 5.0}
      controller.goal[1]: {low: -0.6, high: 0.45}
  save_timeseries: false
sim:
  dt: 0.04             # as ex2_targets_sweep.yaml (the check of dt 0.04 against 0.02 is described there)
  record_dt: 0.1       # motion_jitter from 0.1 s samples here and in ex2_targets_sweep alike
  batch_size: 30
figures:
  - type: workspace_targets
    id: ex2_targets_no_damping
    caption: "Targets behind the rectangle under the Fig 9 controller (no normal damping), coloured by outcome."
    end_points: true
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # Measured at dt 0.04 and, to check it, at 0.02: the same three rates.
  - kind: finding
    metric: collided
    op: eq
    value: false
    over: rate
    min_rate: 0.45
    max_rate: 0.7
    claim: "(sweep) Fig 9's controller keeps out of the rectangle at only part of the targets"
    quote: "In Figure-9 the damping along the normal is removed. This results in a shaky path."
    note: "Measured (seed 3): 34/60 targets without penetration (26 go through, the same 26 at dt 0.02;
      24 of them are targets right of x = 3.5). E.g. target (3.64, 0.02): the gripper lands on the top
      face at 0.33 m/s along the normal and goes through at x = 3.3, t = 6.6 s. Without the damping only
      the PPC's speed term brakes the landing, and over Gamma_o the clamp (V2n = -1 on Gamma') pulls the
      arm in from Gamma_delta down to V2n = 0.75, leaving a static barrier of a0 delta / 8 = 0.04 J
      between there and the face. The paper shows one (unstated) target; at the shipped one Fig 9 keeps
      out. With Example 1's speed gain a1 = k / delta (k = 2, delta = 0.3: 6.67 N s/m instead of 2.5)
      0/60 penetrate, but Fig 8 then reaches 52/60 (not >= 90 %) and Fig 9 40/60: not shipped."
    figure: ex2_targets_no_damping
  - kind: finding
    metric: reached
    op: eq
    value: true
    over: rate
    min_rate: 0.65
    max_rate: 0.9
    claim: "(sweep) without the normal damping the arm reaches the target at only part of the targets"
    quote: "In Figure-9 the damping along the normal is removed. This results in a shaky path."
    note: "Measured (seed 3): 47/60 within 1 cm at 100 s (Fig 8: 57/60), 23 of them through the rectangle
      (see the penetration finding); of the 13 others 3 went through and 10 still bounce on and off the
      top face's band at 100 s (23-39 sign changes of the normal velocity, moving at 0.08-0.55 m/s;
      targets x = 2.7-3.5, where the way round changes side)."
    figure: ex2_targets_no_damping
  # Shakiness over the motion only (motion_jitter: the normal acceleration's RMS over the samples that move
  # >= 1 cm/s), so the time at rest after arrival does not dilute it and the ratio does not depend on the
  # horizon (issue 19 item 4); path_jitter, the RMS over the whole run, gave 32/60.
  - kind: finding
    metric: motion_jitter
    op: gt
    value_from: {run: vector_potential/ex2_targets_sweep, factor: 1.25, paired: true}
    over: rate
    min_rate: 0.4
    max_rate: 0.7
    claim: "(sweep) the path is shakier (motion jitter > 1.25x) than Fig 8's at the same target at only part of them"
    quote: "In Figure-9 the damping along the normal is removed. This results in a shaky path."
    note: "Measured (seed 3): 26/60 targets (ratio median 1.18, range 0.69-1.58); 24 of the 34 that keep
      out of the rectangle. Where the arm goes through the rectangle the path is a smooth straight fall
      (no shake at all), and the joint PD's kd = 3 damps the normal motion about as much as the normal
      damping does (ex2_no_damping.yaml)."
    figure: ex2_targets_no_damping
