<?xml version="1.0"?>
<!-- Found by the urdf fuzzer: joint iiwa_joint_2's child is its parent link; urdfdom refused the file and leaked the links, which own each other. -->
<!--
  KUKA LBR iiwa 14 R820, kinematics written from KUKA's published figures
  (LBR iiwa specification): the distances between the axes along the arm,
  0.360 m (base to axis 2), 0.420 m (axis 2 to 4), 0.400 m (axis 4 to 6) and
  0.126 m (axis 6 to the flange), split between the links as the common
  open-source iiwa description does; the joint ranges (±170, ±120, ±170,
  ±120, ±170, ±120, ±175 deg), the speeds (85, 85, 100, 75, 130, 135,
  135 deg/s) and the torques (320, 320, 176, 176, 110, 40, 40 N·m) of the
  specification. The link masses are estimates (about 20 kg in all, with
  the base). No geometry: the testbed gives each link a capsule.
-->
<robot name="iiwa14">
  <link name="iiwa_link_0"><inertial><mass value="5.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/></inertial></link>
  <link name="iiwa_link_1"><inertial><mass value="4.0"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.02"/></inertial></link>
  <link name="iiwa_link_2"><inertial><mass value="4.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.044"/></inertial></link>
  <link name="iiwa_link_3"><inertial><mass value="3.0"/><inertia ixx="0.08" ixy="0" ixz="0" iyy="0.075" iyz="0" izz="0.01"/></inertial></link>
  <link name="iiwa_link_4"><inertial><mass value="2.7"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.029"/></inertial></link>
  <link name="iiwa_link_5"><inertial><mass value="0.7"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.005"/></inertial></link>
  <link name="iiwa_link_6"><inertial>��ass value="1.8"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0047"/></inertial></link>
  <link name="iiwa_link_7"><inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="iiwa_link_ee"/>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/><child link="iiwa_link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.48352986419" effort="320"/>
  </joint>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/><child link="iiwa_link_1"/>
    <origin xyz="0 0 0.2025" rpy="1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.48352986419" effort="320"/>
  </joint>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/><child link="iiwa_link_3"/>
    <origin xyz="0 0.2045 0" rpy="1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.74532925199" effort="176"/>
  </joint>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/><child link="iiwa_link_4"/>
    <origin xyz="0 0 0.2155" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.30899693899" effort="176"/>
  </joint>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/><child link="iiwa_link_5"/>
    <origin xyz="0 0.1845 0" rpy="-1.57079632679 3.14159265359 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="2.26892802759" effort="110"/>
  </joint>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/><child link="iiwa_link_6"/>
    <origin xyz="0 0 0.2155" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="2.35619449019" effort="40"/>
  </joint>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/><child link="iiwa_link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.57079632679 3.14159265359 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05432619099" upper="3.05432619099" velocity="2.35619449019" effort="40"/>
  </joint>
  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/><child link="iiwa_link_ee"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
</robot>
