# Planning from a point to itself: refused (the planner would return a loop).
name: bad
robots: [panda]
world:
  model: ../../../models/panda.xml
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, 0.25, 0.5]
