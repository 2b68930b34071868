name: description_wrong_joints
robots:
  - {name: panda, description: descriptions/panda_six_joints.yaml}
world:
  model: ../../../models/panda.xml
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
