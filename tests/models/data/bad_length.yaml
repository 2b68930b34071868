# The two-joint description of bad_sign.yaml with a link offset of 9.8 km
# (a typo): refused at its key.
name: two_link
kinematics:
  joints:
    - {convention: dh, d_m: 9811.05, theta_deg: 0, a_m: 0.3, alpha_deg: 0}
    - {convention: hayati, theta_deg: 0, a_m: 0.2, alpha_deg: 0, beta_deg: 0.5, d_m: 0}
  tool: {position_m: [0.05, 0, 0], rpy_deg: [0, 90, 0]}
limits:
  q_min_deg: [-90, -120]
  q_max_deg: [90, 120]
  dq_max_rad_s: [2, 3]
  ddq_max_rad_s2: [10, 20]
  tau_max_Nm: [20, 10]
home_deg: [10, -20]
servo:
  kp_Nm_per_rad: [100, 50]
  kd_Nms_per_rad: [10, 5]
mjcf:
  model_files: [two_link.xml]
  base_body: base
  flange_site: flange
  link_bodies: [link1, link2]
  joints: [joint1, joint2]
  actuators: [motor1, motor2]
