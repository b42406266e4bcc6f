<!-- gaitlab five-link planar biped (Table II of the paper), pinned at the stance
     foot, for a MuJoCo timing baseline (tools/mujoco/bench.c).
     x-z plane, hinges about +y, gravity 9.8 m/s^2 along -z. No free joint, no
     contacts (every geom has contype=conaffinity=0). At qpos = 0 every link is
     vertical: stance shank, stance thigh and torso point up (+z), swing thigh and
     swing shank point down (-z). Mass and inertia come from <inertial> only; the
     capsules are for looking at the model and carry no mass. -->
<mujoco model="gaitlab_biped">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.8"/>

  <default>
    <joint type="hinge" axis="0 1 0" damping="0" armature="0" limited="false"/>
    <geom type="capsule" size="0.02" contype="0" conaffinity="0" mass="0"/>
    <motor gear="1" ctrllimited="false"/>
  </default>

  <worldbody>
    <!-- stance shank: lower end (foot) at the origin, COM 0.19 m above it -->
    <body name="stance_shank" pos="0 0 0">
      <joint name="ankle" pos="0 0 0"/>
      <inertial pos="0 0 0.19" mass="3.02" diaginertia="0.28 0.28 0.28"/>
      <geom fromto="0 0 0 0 0 0.37"/>

      <!-- stance thigh: lower end at the stance knee, COM 0.26 m above it -->
      <body name="stance_thigh" pos="0 0 0.37">
        <joint name="stance_knee" pos="0 0 0"/>
        <inertial pos="0 0 0.26" mass="6.50" diaginertia="1.17 1.17 1.17"/>
        <geom fromto="0 0 0 0 0 0.52"/>

        <!-- torso: from the hip up, COM 0.38 m above the hip -->
        <body name="torso" pos="0 0 0.52">
          <joint name="stance_hip" pos="0 0 0"/>
          <inertial pos="0 0 0.38" mass="44.07" diaginertia="16.53 16.53 16.53"/>
          <geom fromto="0 0 0 0 0 0.75" size="0.05"/>
        </body>

        <!-- swing thigh: from the hip down, COM L - 0.26 = 0.26 m below the hip -->
        <body name="swing_thigh" pos="0 0 0.52">
          <joint name="swing_hip" pos="0 0 0"/>
          <inertial pos="0 0 -0.26" mass="6.50" diaginertia="1.17 1.17 1.17"/>
          <geom fromto="0 0 0 0 0 -0.52"/>

          <!-- swing shank: from the swing knee down, COM 0.37 - 0.19 = 0.18 m below it -->
          <body name="swing_shank" pos="0 0 -0.52">
            <joint name="swing_knee" pos="0 0 0"/>
            <inertial pos="0 0 -0.18" mass="3.02" diaginertia="0.28 0.28 0.28"/>
            <geom fromto="0 0 0 0 0 -0.37"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="ankle" joint="ankle"/>
    <motor name="stance_knee" joint="stance_knee"/>
    <motor name="stance_hip" joint="stance_hip"/>
    <motor name="swing_hip" joint="swing_hip"/>
    <motor name="swing_knee" joint="swing_knee"/>
  </actuator>
</mujoco>
