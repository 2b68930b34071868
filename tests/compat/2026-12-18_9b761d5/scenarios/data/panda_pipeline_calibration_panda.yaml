# Calibrated panda, written by testbed run: scenario scenarios/panda_pipeline.yaml (panda_pipeline), step calibration (calibrate_geometry), seed 5.
# kinematics: identified (base in the panda_link0 frame); everything else copied from models/robots/panda.yaml.
# Load it with robots: [{name: panda, description: <this file>}].
name: panda

kinematics:
  joints:
    - {convention: transforms, before: {position_m: [0, 0, 0], rpy_rad: [0, 0, 0]}, after: {position_m: [0.0005069495344895274, 7.345951103357151e-05, 0.3329999746992178], rpy_rad: [-1.5711861429717475, 0, 0]}, theta_rad: 0}
    - {convention: transforms, before: {position_m: [0, 0, 0], rpy_rad: [0, 0, 0]}, after: {position_m: [0.00039518634357486827, -0.0004752223596334531, 0], rpy_rad: [1.5706295021647636, 0, 0]}, theta_rad: -0.0007501474083143553}
    - {convention: transforms, before: {position_m: [0, 0, 0], rpy_rad: [0, 0, 0]}, after: {position_m: [0.08219062840792164, -0.0008509539850828126, 0.3159998536108573], rpy_rad: [1.5698337710132537, 0, 0]}, theta_rad: -7.509084458286621e-05}
    - {convention: transforms, before: {position_m: [0, 0, 0], rpy_rad: [0, 0, 0]}, after: {position_m: [-0.08239504150151826, -0.000265565585492654, 0], rpy_rad: [-1.571728933805871, 0, 0]}, theta_rad: 0.0011429698965339631}
    - {convention: transforms, before: {position_m: [0, 0, 0], rpy_rad: [0, 0, 0]}, after: {position_m: [3.1610489187483155e-05, 0.0005054545070981578, 0.3839999301952939], rpy_rad: [1.5701933622943287, 0, 0]}, theta_rad: -0.00051963919002953}
    - {convention: transforms, before: {position_m: [0, 0, 0], rpy_rad: [0, 0, 0]}, after: {position_m: [0.08803817739643681, 0, 0], rpy_rad: [1.5706866036320295, 0, 0]}, theta_rad: -0.0019292305243421336}
    - {convention: transforms, before: {position_m: [0, 0, 0], rpy_rad: [0, 0, 0]}, after: {position_m: [0, 0, 0], rpy_rad: [0, 0, 0]}, theta_rad: 0}
  base: {position_m: [-0.00016712720291378602, 0.0012005981094658225, 0.002914159764768831], rpy_rad: [0.001988121639866359, 0.0025462952036677446, -0.0027914534786359925]}
  tool: {position_m: [0, 0, 0.107], rpy_rad: [0, 0, 0]}

limits:
  q_min_rad: [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
  q_max_rad: [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
  dq_max_rad_s: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
  ddq_max_rad_s2: [15, 7.5, 10, 12.5, 15, 20, 20]
  tau_max_Nm: [87, 87, 87, 87, 12, 12, 12]

home_rad: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]

servo:
  kp_Nm_per_rad: [600, 600, 600, 600, 250, 150, 50]
  kd_Nms_per_rad: [50, 50, 50, 50, 30, 25, 15]

mjcf:
  model_files: [panda.xml, scene.xml]
  base_body: panda_link0
  flange_site: panda_flange
  link_bodies: [panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7]
  joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  actuators: [panda_motor1, panda_motor2, panda_motor3, panda_motor4, panda_motor5, panda_motor6, panda_motor7]
  reflector_sites: [panda_reflector1, panda_reflector2, panda_reflector3]
