# Fig 6: the path of the gripper in free space (u_l = 0): joint PD only, no steering control.
extends: _ex2_base.yaml
description: Polar arm, joint PD only; the free path to the target crosses the rectangle.
figures:
  - type: workspace_path
    id: fig6
    caption: "Figure-6 Robot path in the free space."
expect:
  - metric: min_clearance
    op: lt
    value: 0.0
    claim: "Fig 6: the free path crosses the rectangle (the target is behind it)"
    figure: fig6
  - metric: reached
    op: eq
    value: true
    claim: "Fig 6: in free space the PD drives the gripper to the target"
    figure: fig6
