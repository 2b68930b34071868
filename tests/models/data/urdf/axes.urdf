<?xml version="1.0"?>
<!-- A five-joint arm whose joints turn about every kind of axis (z, y, -x, a
     tilted one, -z), with fixed joints before the first joint, between two
     joints and after the last, a continuous joint, and a camera fixed off the
     chain: what tests/models/urdf_reader_test.cc reads. -->
<robot name="axes">
  <link name="base"/>
  <link name="plate"><inertial><mass value="1.0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="l1"><inertial><mass value="2.0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="l2"><inertial><mass value="1.5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="camera"><inertial><mass value="0.25"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="l3"><inertial><mass value="1.25"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="l3b"><inertial><mass value="0.5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="l4"><inertial><mass value="0.75"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="l5"><inertial><mass value="0.5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="tool0"/>
  <joint name="mount" type="fixed">
    <parent link="base"/><child link="plate"/>
    <origin xyz="0.1 0 0.05" rpy="0 0 0.3"/>
  </joint>
  <joint name="j1" type="revolute">
    <parent link="plate"/><child link="l1"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="1.5" effort="150"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.05 0.1" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="1.5" effort="150"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="l2"/><child link="camera"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit velocity="2" effort="60"/>
  </joint>
  <joint name="spacer" type="fixed">
    <parent link="l3"/><child link="l3b"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l3b"/><child link="l4"/>
    <origin xyz="0.1 0.02 0" rpy="0 0.4 0"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-2.5" upper="2.5" velocity="2.5" effort="30"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 0.12" rpy="0.1 -0.2 0.3"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3" upper="3" velocity="3" effort="10"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="l5"/><child link="tool0"/>
    <origin xyz="0 0 0.08" rpy="3.14159265358979 0 0"/>
  </joint>
</robot>
