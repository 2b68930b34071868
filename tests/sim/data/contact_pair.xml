<!-- A 2 kg ball resting on a mocap plate ("head"), a second ball on the floor:
     the plate carries exactly m·g once the ball has settled. -->
<mujoco model="contact_pair">
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="plate" mocap="true" pos="0 0 0.1">
      <geom type="box" size="0.1 0.1 0.01"/>
    </body>
    <body name="robot">
      <freejoint/>
      <geom type="sphere" size="0.03" pos="0 0 0" mass="2"/>
    </body>
    <body name="bystander" pos="0.5 0 0.03">
      <freejoint/>
      <geom type="sphere" size="0.03" mass="1"/>
    </body>
  </worldbody>
</mujoco>
