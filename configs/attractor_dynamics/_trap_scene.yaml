# attractor_dynamics, a scene where Khatib's potential has a real local minimum (base file of the trap_*
# configs, not run on its own). The paper's footnote 2: "the summation of the contributions from target and obstacles, may result
# in a minimum other than the target's position". The Fig-2 scene (one disc) has a saddle there, not a
# minimum (khatib_critical_points.yaml); two discs side by side with the target behind the gap between
# them have a true minimum in front of the gap (trap_critical_points.yaml: Hessian eigenvalues > 0).
# * Obstacles: two discs of radius 0.1 m (the Fig-2 pole) centred at (0, +-0.25): the gap between their
#   surfaces is 0.30 m, narrower than the robot's 0.40 m diameter, so nobody passes through it; the
#   robot must go around the pair (0.70 m wide with the discs).
# * Target (1.2, 0): 1.1 m behind the discs' rear surfaces on the symmetry line, i.e. behind the gap.
#   Its rim distance to each disc, |(1.2, 0.25)| - 0.1 - R = 0.93 m, exceeds d0 = 0.5 m (U's minimum at the
#   target is the quadratic well's) and is where NLAD's repulsion beta1 exp(-0.93/beta2) = 0.25 /s is
#   weaker than the target's lambda_t = 1 /s. (At 0.8 m, rim distance 0.54 m, the repulsion of the sensors
#   that see the pair is 2.9 /s: the NLAD robot circles the target 15-33 cm away, measured, and a target
#   that close to obstacles is a different test.)
# * Robot: the same disc robot as in the Fig-2 scene (R = 0.2 m); collision = centre within R of a
#   surface. Start 1.8 m before the pair's centre line, facing the target through the gap, at rest.
paper: attractor_dynamics
obstacles:
  - name: upper
    shape: {type: circle, center: [0.0, 0.25], radius: 0.1}
  - name: lower
    shape: {type: circle, center: [0.0, -0.25], radius: 0.1}
controller:
  goal: [1.2, 0.0]
  goal_tolerance: 0.05
sim:
  t_final: 90.0              # the NLAD robot goes around the 0.7 m pair at <= 0.1 m/s (measured 45-51 s)
  dt: 0.01
  record_dt: 0.1
  seed: 7
  stop_at_goal: true
  goal_speed_tolerance: 0.05
