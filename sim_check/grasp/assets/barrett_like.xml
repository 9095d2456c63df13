<!-- A three-finger hand in the style of the Barrett BH8-282 (our own model, not the vendor's).
     Palm frame: z is the palm normal (the approach direction), the site `palm_centre` sits on the palm face.
     f3 is the fixed "thumb" at -x; f1 and f2 sit at +x and spread symmetrically about z: at spread 0 they
     oppose f3 (wraps, power), at spread pi/2 they oppose each other (pinch). Links: proximal 7 cm, distal 5.5 cm. -->
<mujoco model="barrett_like">
  <compiler angle="radian"/>
  <default>
    <default class="bh">
      <joint damping="0.05" armature="0.002" limited="true"/>
      <geom contype="1" conaffinity="0" condim="4" friction="1 0.005 0.0001" rgba="0.22 0.22 0.26 1"/>
      <position kp="10" ctrllimited="true" forcelimited="true" forcerange="-4 4"/>
      <default class="bh_spread">
        <position kp="20" forcerange="-4 4"/>
      </default>
    </default>
  </default>
  <worldbody>
    <body name="palm" childclass="bh">
      <inertial mass="0.6" pos="0 0 0.02" diaginertia="0.0008 0.0008 0.0008"/>
      <geom name="palm" type="cylinder" size="0.045 0.02" pos="0 0 0.02" rgba="0.7 0.7 0.72 1"/>
      <site name="palm_centre" pos="0 0 0.04" size="0.004" group="3"/>
      <body name="f3_prox" pos="-0.03 0 0.04">
        <inertial mass="0.05" pos="0 0 0.035" diaginertia="2e-5 2e-5 5e-6"/>
        <joint name="f3_j1" axis="0 1 0" range="-0.2 2.4"/>
        <geom name="f3_prox" type="capsule" fromto="0 0 0.004 0 0 0.07" size="0.011"/>
        <body name="f3_dist" pos="0 0 0.07">
          <inertial mass="0.03" pos="0 0 0.027" diaginertia="1e-5 1e-5 3e-6"/>
          <joint name="f3_j2" axis="0 1 0" range="0 1.4"/>
          <geom name="f3_dist" type="capsule" fromto="0 0 0 0 0 0.05" size="0.0095"/>
        </body>
      </body>
      <body name="f1_base" pos="0.03 0.025 0.04">
        <inertial mass="0.02" pos="0 0 0" diaginertia="2e-6 2e-6 2e-6"/>
        <joint name="f1_spread" axis="0 0 1" range="0 1.6"/>
        <body name="f1_prox">
          <inertial mass="0.05" pos="0 0 0.035" diaginertia="2e-5 2e-5 5e-6"/>
          <joint name="f1_j1" axis="0 -1 0" range="-0.2 2.4"/>
          <geom name="f1_prox" type="capsule" fromto="0 0 0.004 0 0 0.07" size="0.011"/>
          <body name="f1_dist" pos="0 0 0.07">
            <inertial mass="0.03" pos="0 0 0.027" diaginertia="1e-5 1e-5 3e-6"/>
            <joint name="f1_j2" axis="0 -1 0" range="0 1.4"/>
            <geom name="f1_dist" type="capsule" fromto="0 0 0 0 0 0.05" size="0.0095"/>
          </body>
        </body>
      </body>
      <body name="f2_base" pos="0.03 -0.025 0.04">
        <inertial mass="0.02" pos="0 0 0" diaginertia="2e-6 2e-6 2e-6"/>
        <joint name="f2_spread" axis="0 0 -1" range="0 1.6"/>
        <body name="f2_prox">
          <inertial mass="0.05" pos="0 0 0.035" diaginertia="2e-5 2e-5 5e-6"/>
          <joint name="f2_j1" axis="0 -1 0" range="-0.2 2.4"/>
          <geom name="f2_prox" type="capsule" fromto="0 0 0.004 0 0 0.07" size="0.011"/>
          <body name="f2_dist" pos="0 0 0.07">
            <inertial mass="0.03" pos="0 0 0.027" diaginertia="1e-5 1e-5 3e-6"/>
            <joint name="f2_j2" axis="0 -1 0" range="0 1.4"/>
            <geom name="f2_dist" type="capsule" fromto="0 0 0 0 0 0.05" size="0.0095"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <exclude body1="palm" body2="f1_base"/>
    <exclude body1="palm" body2="f2_base"/>
  </contact>
  <actuator>
    <position name="f1_spread" class="bh_spread" joint="f1_spread" ctrlrange="0 1.6"/>
    <position name="f2_spread" class="bh_spread" joint="f2_spread" ctrlrange="0 1.6"/>
    <position name="f1_j1" class="bh" joint="f1_j1" ctrlrange="-0.2 2.4"/>
    <position name="f1_j2" class="bh" joint="f1_j2" ctrlrange="0 1.4"/>
    <position name="f2_j1" class="bh" joint="f2_j1" ctrlrange="-0.2 2.4"/>
    <position name="f2_j2" class="bh" joint="f2_j2" ctrlrange="0 1.4"/>
    <position name="f3_j1" class="bh" joint="f3_j1" ctrlrange="-0.2 2.4"/>
    <position name="f3_j2" class="bh" joint="f3_j2" ctrlrange="0 1.4"/>
  </actuator>
</mujoco>
