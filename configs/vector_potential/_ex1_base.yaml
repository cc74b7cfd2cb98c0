# vector_potential, Example 1 (eqs 15-19): a 1-D unit mass driven from x(0) = 1 to x = 0.
# Base file shared by the ex1_* configs (files starting with "_" are bases, not run on their own).
paper: vector_potential
plant:
  type: point_mass_1d
  mass: 1.0            # m = 1 (paper: "m and k are taken equal to unity")
controller:
  goal: [0.0]          # X(inf) = 0
  goal_tolerance: 0.01
  terms:
    # u_g = -(b x' + k x), eq 16, with k = 1 and b = 2 xi (m = k = 1).
    # The paper's "x'' + 2 xi w x' + w^2 x = 1/2 u_l" carries a stray 1/2; we take m x'' = u_g + u_l (eq 15).
    - {type: pd_goal, name: goal, kp: 1.0, kd: 0.6}   # xi = 0.3 -> b = 0.6
initial: {x: 1.0, v: 0.0}
sim:
  t_final: 20.0        # paper's plots are not legible; 20 s covers the decay of the xi = 0.3 response
  dt: 1.0e-3           # fixed-step RK4; the step is not given in the paper
  record_dt: 1.0e-2
