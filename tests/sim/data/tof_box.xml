<!-- A rangefinder site looking up (+z) at a box on a mocap body, with a geom
     of its own body right in front of it (which the ray must ignore). -->
<mujoco model="tof_box">
  <option timestep="0.001" gravity="0 0 0"/>
  <worldbody>
    <body name="sensor_body" pos="0 0 0.1">
      <geom name="own_cover" type="box" pos="0 0 0.01" size="0.01 0.01 0.002"/>
      <site name="tof" pos="0 0 0" size="0.002"/>
    </body>
    <body name="target" mocap="true" pos="0 0 0.16">
      <geom name="plate" type="box" size="0.05 0.05 0.01"/>
    </body>
  </worldbody>
  <sensor>
    <rangefinder name="tof" site="tof"/>
  </sensor>
</mujoco>
