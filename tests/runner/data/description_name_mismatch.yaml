name: description_name_mismatch
robots:
  - {name: panda, description: ../../../models/robots/kr5.yaml}
world:
  model: ../../../models/panda.xml
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
