<!-- A two-finger parallel-jaw gripper (our own model). Palm frame: z is the palm normal (the approach
     direction), the site `palm_centre` sits on the palm face between the fingers; the fingers slide along x
     (10.8 cm maximum opening between the pads, 9 cm long fingers). -->
<mujoco model="parallel_gripper">
  <compiler angle="radian"/>
  <default>
    <default class="pg">
      <joint type="slide" axis="1 0 0" damping="5" armature="0.01" limited="true" range="0 0.058"/>
      <geom contype="1" conaffinity="0" condim="4" friction="1 0.005 0.0001" rgba="0.22 0.22 0.26 1"/>
      <position kp="400" ctrllimited="true" ctrlrange="0 0.058" forcelimited="true" forcerange="-25 25"/>
    </default>
  </default>
  <worldbody>
    <body name="palm" childclass="pg">
      <inertial mass="0.5" pos="0 0 0.015" diaginertia="0.0006 0.0006 0.0006"/>
      <geom name="palm" type="box" size="0.072 0.022 0.015" pos="0 0 0.015" rgba="0.7 0.7 0.72 1"/>
      <site name="palm_centre" pos="0 0 0.03" size="0.004" group="3"/>
      <body name="left" pos="-0.06 0 0.03">
        <inertial mass="0.04" pos="0 0 0.045" diaginertia="2e-5 2e-5 5e-6"/>
        <joint name="left" axis="1 0 0"/>
        <geom name="left" type="box" size="0.006 0.02 0.045" pos="0 0 0.046"/>
      </body>
      <body name="right" pos="0.06 0 0.03">
        <inertial mass="0.04" pos="0 0 0.045" diaginertia="2e-5 2e-5 5e-6"/>
        <joint name="right" axis="-1 0 0"/>
        <geom name="right" type="box" size="0.006 0.02 0.045" pos="0 0 0.046"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="left" class="pg" joint="left"/>
    <position name="right" class="pg" joint="right"/>
  </actuator>
</mujoco>
