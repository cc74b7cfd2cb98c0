"""Small spec texts the tests build on: the Ex1 point mass with a goal PD, and its position PPC."""

POINT_MASS = """plant: {type: point_mass_1d}
controller:
  goal: [0.0]
  terms: [{type: pd_goal, name: goal, kp: 1.0, kd: 0.6}]
"""

POSITION_PPC = "  - {type: position_bound, name: ppc_x, bound: 0.0, side: lower, ppc: {width: 0.3, gain: 2.0}}\n"
