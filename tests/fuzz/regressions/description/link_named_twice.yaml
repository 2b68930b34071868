# Found by the description fuzzer: panda_link6 named twice in link_bodies loaded,
# and the URDF export of the description was invalid (a link not unique).
# Franka Emika Panda. Read by the C++ catalog (models/description/) and by
# models/tools/write_frames.py, which writes the MJCF models from it: edit
# here, then rerun the script. Keys: models/robots/README.md.
name: panda

kinematics:
  # Craig's modified DH, Franka's published table (Franka Control Interface
  # documentation, "Robot and interface specifications"); seed 001's nominal
  # lengths are its d1, d3, a4, a5, d5 andpanda_joint7 a7.
  joints:
    - {convention: mdh, a_m: 0, alpha_deg: 0, d_m: 0.333, theta_deg: 0}
    - {convention: mdh, a_m: 0, alpha_deg: -90, d_m: 0, theta_deg: 1}
    - {convention: mdh, a_m: 0, alpha_deg: 90, d_m: 0.316, theta_deg: 0}
    - {convention: mdh, a_m: 0.0825, alpha_deg: 90, d_m: 0, theta_deg: 0}
    - {convention: mdh, a_m: -0.0825, alpha_deg: -90, d_m: 0.384, theta_deg: 0}
    - {convention: mdh, a_m: 0, alpha_deg: 90, d_m: 0, theta_deg: 0}
    - {convention: mdh, a_m: 0.088, alpha_deg: 90, d_m: 0, theta_deg: 0}
  # Flange 0.107 m alongÂÖ»ﬂ◊πçûnka's F frame).
  tool: {position_m: [0, 0, 0.107], rpy_deg: [0, 0, 0]}

limits:
  # Franka's published joint limits (same document).
  q_min_rad: [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
  q_max_rad: [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
  dq_max_rad_s: [2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100]
  ddq_max_rad_s2: [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
  tau_max_Nm: [87, 87, 87, 87, 12, 12, 12]

# Franka's "ready" pose: collision-free, flange pointing down.
home_deg: [0, -45, 0, -135, 0, 90, 45]

servo:
  # Stiff enough for sub-milliradian tracking with gravity feedforward, and
  # well inside the 1 kHz stability limit of each joint's inertia.
  kp_Nm_per_rad: [600, 600, 600, 600, 250, 150, 50]
  kd_Nms_per_rad: [50, 50, 50, 50, 30, 25, 15]

mjcf:
  model_files: [panda.xml, scene.xml]
  base_body: panda_link0
  flange_site: panda_flange
  link_bodies: [panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6,
                panda_link6]
  joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6,
           panda_joint7]
  actuators: [panda_motor1, panda_motor2, panda_motor3, panda_motor4, panda_motor5, panda_motor6,
              panda_motor7]
  # Laser-tracker reflectors on a plate at the flange (write_frames.py).
  reflector_sites: [panda_reflector1, panda_reflector2, panda_reflector3]
