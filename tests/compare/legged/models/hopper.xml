<!-- Hopper as Gymnasium's Hopper-v5 simulates it, written for pidail's
     comparison programs from the model's published facts (see
     tests/compare/legged/README.md). Capsules are given by their end points;
     every default the v5 model relies on is spelled out. -->
<mujoco model="pidail_compare_hopper">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.002" integrator="RK4"/>

  <default>
    <!-- Leg hinges: limited, with armature 1 and damping 1. -->
    <joint type="hinge" limited="true" armature="1" damping="1"/>
    <!-- Every geom, the floor included, collides with every other one and
         engages 1 mm early; the robot's own geoms have frictionless (condim
         1) contacts, the floor's condim 3 wins against them. -->
    <geom type="capsule" density="1000" contype="1" conaffinity="1" condim="1" margin="0.001"
          solref="0.02 1" solimp="0.8 0.8 0.01"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="20 20 0.125" condim="3"/>

    <!-- Torso: 0.4 m upright capsule, centre 1.25 m above the floor. -->
    <body name="torso" pos="0 0 1.25">
      <joint name="rootx" type="slide" axis="1 0 0" pos="0 0 -1.25" limited="false" armature="0" damping="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" pos="0 0 -1.25" ref="1.25" limited="false" armature="0" damping="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" pos="0 0 0" limited="false" armature="0" damping="0"/>
      <geom name="torso_geom" fromto="0 0 -0.2 0 0 0.2" size="0.05" friction="0.9"/>

      <!-- Thigh: hip at the torso's lower end, 0.45 m down. -->
      <body name="thigh" pos="0 0 -0.2">
        <joint name="thigh_joint" axis="0 -1 0" pos="0 0 0" range="-150 0"/>
        <geom name="thigh_geom" fromto="0 0 -0.45 0 0 0" size="0.05" friction="0.9"/>

        <!-- Shin: 0.5 m, body origin at its middle, knee 0.25 m above. -->
        <body name="leg" pos="0 0 -0.7">
          <joint name="leg_joint" axis="0 -1 0" pos="0 0 0.25" range="-150 0"/>
          <geom name="leg_geom" fromto="0 0 -0.25 0 0 0.25" size="0.04" friction="0.9"/>

          <!-- Foot: horizontal capsule 0.1 m above the floor from world x
               -0.13 to 0.26; body origin at x 0.13 on the floor line. -->
          <body name="foot" pos="0.13 0 -0.35">
            <joint name="foot_joint" axis="0 -1 0" pos="-0.13 0 0.1" range="-45 45"/>
            <geom name="foot_geom" fromto="-0.26 0 0.1 0.13 0 0.1" size="0.06" friction="2.0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor joint="thigh_joint" gear="200" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="leg_joint" gear="200" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="foot_joint" gear="200" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
