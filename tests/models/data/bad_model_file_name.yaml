# two_link.yaml with a control character (a tab) in a model file name: refused
# at model_files (the description fuzzer found a NUL there, which no YAML
# scalar writes back).
name: two_link
kinematics:
  joints:
    - {convention: dh, d_m: 0.1, theta_deg: 0, a_m: 0.3, alpha_deg: 0}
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
  model_files: ["two_li\tnk.xml"]
  base_body: base
  flange_site: flange
  link_bodies: [link1, link2]
  joints: [joint1, joint2]
  actuators: [motor1, motor2]
controller_angles:
  mirrored:
    sign: [1, -1]
    offset_deg: [0, 90]
