<!-- Small scene for the off-screen rendering tests (tests/sim/render_test.cc).
     Camera "front" looks along +y from (0, -3, 0.5) with world +z up, so its
     optical axis passes through (x=0, z=0.5): points at z=0.5 land on the image's
     centre row, points above it in the upper half. Shadows are off so overlay
     tests can predict exactly which pixels change. -->
<mujoco model="render_scene">
  <visual>
    <!-- MuJoCo's default buffer size, spelled out: the tests render larger. -->
    <global offwidth="640" offheight="480"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0.3 -1" directional="true" castshadow="false"
           diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.55 0.55 0.6 1"/>
    <geom name="red_box" type="box" pos="-0.7 0.3 0.2" size="0.2 0.2 0.2" rgba="0.9 0.1 0.1 1"/>
    <geom name="green_ball" type="sphere" pos="0.7 0.3 0.25" size="0.25" rgba="0.1 0.8 0.1 1"/>
    <!-- Distinct colours for the row-order check: magenta high, cyan low. -->
    <geom name="magenta_ball" type="sphere" pos="0 0.5 1.6" size="0.15" rgba="1 0 1 1"/>
    <geom name="cyan_box" type="box" pos="0 -1.2 0.08" size="0.12 0.12 0.08" rgba="0 1 1 1"/>
    <!-- Rangefinder shooting along +x at a post on the right; the post has its
         own body because a rangefinder ignores the geoms of its site's body. -->
    <site name="ranger" pos="-1.2 -0.5 0.2" zaxis="1 0 0" size="0.03" rgba="1 1 0 1"/>
    <body name="post" pos="1.2 -0.5 0.4">
      <geom name="blue_post" type="box" size="0.05 0.05 0.4" rgba="0.1 0.2 0.9 1"/>
    </body>
    <camera name="front" pos="0 -3 0.5" xyaxes="1 0 0 0 0 1"/>
    <camera name="top" pos="0 0 5" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
  <sensor>
    <rangefinder name="range" site="ranger"/>
  </sensor>
</mujoco>
