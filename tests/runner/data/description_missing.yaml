name: description_missing
robots:
  - {name: panda, description: descriptions/no_such_file.yaml}
world:
  model: ../../../models/panda.xml
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
