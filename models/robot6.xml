<!--
  The 6-axis robot of the MRTSLTP paper (section 4.3, table 1, Fig. 15), for MuJoCo 2.2.2.
  Details and sources: docs/robot-model.md. In brief:

  Kinematics. Every body frame is the modified (Craig) DH frame i of table 1, so that the world
  frame is the robot's base frame 0 (shoulder height, z up; the pedestal reaches below it) and the
  site "tcp" is the tool centre of robot/kinematics (agreement to 1e-9 m is a test). A link
  transform RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i) with theta_i = q_i + offset_i
  is written as body pos = (a_{i-1}, -sin(alpha_{i-1}) d_i, cos(alpha_{i-1}) d_i) (metres),
  quat = qx(alpha_{i-1}) * qz(offset_i), then a hinge about the body's z axis with q_i as qpos.
  Joint ranges are table 1's, in radians.

  Dynamics: assumptions, not data of the paper (which gives none). A 6 kg payload arm of about 0.9 m
  reach weighs 27-54 kg (Fanuc LR Mate 200iD/7L 27 kg, Yaskawa GP7 34 kg, KUKA KR 6 R900 sixx 52 kg,
  ABB IRB 1200-5/0.9 54 kg, manufacturers' data sheets). Here: 31.6 kg moving (links 1-6) on a fixed
  base. Each link's inertia is that of a solid cylinder or box of its mass and rough size, about its
  centre of mass.

  The plant (docs/robot-model.md, "The plant"): per axis a rotor body rotorN with hinge mN (joint-side
  radians, motor angle / gear) in the parent of linkN, a motor actuator actN on it (ctrl = the
  drive's torque at the joint side), and the reducer as the fixed tendon twistN = mN - jN, a
  spring-damper; the payload is the body "payload" at the tool centre. The armatures, friction,
  stiffnesses, damping and payload mass written here are placeholders: sim::Robot sets them from
  the scenario's plant (preset paper-bench or loaded) when it loads the model.
-->
<mujoco model="mrtsltp_robot6">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false"/>
  <option timestep="0.0005" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>
  <size njmax="50" nconmax="10"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.85 0.9 0.95" rgb2="0.4 0.5 0.6"
             width="256" height="256"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.78 0.8 0.82" rgb2="0.68 0.7 0.72"
             width="256" height="256"/>
    <material name="floor" texture="floor" texrepeat="8 8" reflectance="0.05"/>
    <material name="orange" rgba="0.93 0.45 0.1 1" specular="0.4" shininess="0.5"/>
    <material name="grey" rgba="0.22 0.23 0.26 1" specular="0.3" shininess="0.4"/>
    <material name="steel" rgba="0.7 0.72 0.75 1" specular="0.6" shininess="0.8"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" material="orange"/>
    <joint type="hinge" axis="0 0 1" limited="true"/>
    <!-- A motor rotor: a hinge about the joint's axis, in joint-side radians (motor angle / gear),
         unlimited; its armature, friction and damping are the plant's (sim/plant/robot.cpp). -->
    <default class="rotor">
      <joint type="hinge" axis="0 0 1" limited="false" armature="1" damping="0" frictionloss="0"/>
    </default>
    <default class="motor">
      <geom type="cylinder" material="grey"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="1.5 -1.5 2.0" dir="-0.5 0.5 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <camera name="overview" pos="1.4 -1.4 0.25" xyaxes="0.759 0.651 0 -0.171 0.199 0.965"/>
    <geom name="floor" type="plane" pos="0 0 -0.9" size="2 2 0.05" material="floor"/>
    <!-- Fixed base (visual only, no mass): the base housing sits on a bracket cantilevered from a
         column behind it, because the paper's paths (sections 4.3, 5.2) reach 540 mm below the
         shoulder at 110 mm from axis 1, where a pedestal under the base would stand. -->
    <geom name="column" type="cylinder" fromto="-0.4 0 -0.9 -0.4 0 -0.48" size="0.1" material="grey"/>
    <geom name="bracket" type="box" pos="-0.25 0 -0.45" size="0.25 0.12 0.03" material="grey"/>
    <geom name="base" type="cylinder" fromto="0 0 -0.42 0 0 -0.3" size="0.13"/>

    <!-- Frame 1: a_0 = 0, alpha_0 = 0, offset 0, d_1 = 0. -->
    <body name="rotor1" pos="0 0 0" quat="1 0 0 0">
      <joint name="m1" class="rotor"/>
      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
    </body>
    <body name="link1" pos="0 0 0" quat="1 0 0 0">
      <joint name="j1" range="-2.9670597283903604 2.9670597283903604"/>
      <inertial pos="0.04 0 -0.08" mass="12" diaginertia="0.11 0.11 0.09"/>
      <geom name="turret" type="cylinder" fromto="0 0 -0.3 0 0 -0.12" size="0.12"/>
      <geom name="shoulder_arm" type="capsule" fromto="0 0 -0.12 0.085 0 0" size="0.085"/>
      <geom name="j2_motor" class="motor" fromto="0.085 -0.15 0 0.085 0.11 0" size="0.075"/>

      <!-- Frame 2: a_1 = 85 mm, alpha_1 = -90 deg, offset -90 deg, d_2 = 0. -->
      <body name="rotor2" pos="0.085 0 0" quat="0.5 -0.5 -0.5 -0.5">
        <joint name="m2" class="rotor"/>
        <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
      </body>
      <body name="link2" pos="0.085 0 0" quat="0.5 -0.5 -0.5 -0.5">
        <joint name="j2" range="-1.605702911834783 2.3561944901923448"/>
        <inertial pos="0.17 0 -0.07" mass="8" diaginertia="0.02 0.106 0.106"/>
        <geom name="upper_arm" type="capsule" fromto="0 0 -0.1 0.38 0 -0.1" size="0.06"/>
        <geom name="j3_motor" class="motor" fromto="0.38 0 -0.17 0.38 0 0.03" size="0.065"/>

        <!-- Frame 3: a_2 = 380 mm, alpha_2 = 0, offset 0, d_3 = 0. -->
        <body name="rotor3" pos="0.38 0 0" quat="1 0 0 0">
          <joint name="m3" class="rotor"/>
          <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
        </body>
        <body name="link3" pos="0.38 0 0" quat="1 0 0 0">
          <joint name="j3" range="-2.2514747350726849 2.0245819323134224"/>
          <inertial pos="0.07 0.08 0" mass="6" diaginertia="0.03 0.02 0.03"/>
          <geom name="elbow" type="capsule" fromto="0 0 0 0.085 0 0" size="0.07"/>
          <geom name="forearm_housing" type="capsule" fromto="0.085 -0.05 0 0.085 0.17 0" size="0.065"/>

          <!-- Frame 4 (wrist centre): a_3 = 85 mm, alpha_3 = -90 deg, offset 0, d_4 = 425 mm. -->
          <body name="rotor4" pos="0.085 0.425 0" quat="0.70710678118654757 -0.70710678118654757 0 0">
            <joint name="m4" class="rotor"/>
            <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
          </body>
          <body name="link4" pos="0.085 0.425 0" quat="0.70710678118654757 -0.70710678118654757 0 0">
            <joint name="j4" range="-2.7925268031909272 2.7925268031909272"/>
            <inertial pos="0 0 -0.15" mass="3.5" diaginertia="0.028 0.028 0.0044"/>
            <geom name="forearm" type="capsule" fromto="0 0 -0.25 0 0 -0.07" size="0.05"/>
            <geom name="wrist_fork" type="capsule" fromto="0 0 -0.07 0 0 -0.02" size="0.05" material="grey"/>

            <!-- Frame 5: a_4 = 0, alpha_4 = 90 deg, offset 0, d_5 = 0. -->
            <body name="rotor5" pos="0 0 0" quat="0.70710678118654757 0.70710678118654757 0 0">
              <joint name="m5" class="rotor"/>
              <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
            </body>
            <body name="link5" pos="0 0 0" quat="0.70710678118654757 0.70710678118654757 0 0">
              <joint name="j5" range="-2.0943951023931953 2.0943951023931953"/>
              <inertial pos="0 0.02 0" mass="1.5" diaginertia="0.002 0.002 0.0015"/>
              <geom name="wrist" type="cylinder" fromto="0 0 -0.05 0 0 0.05" size="0.045"/>
              <geom name="wrist_nose" type="capsule" fromto="0 0 0 0 0.045 0" size="0.04"/>

              <!-- Frame 6 (flange): a_5 = 0, alpha_5 = -90 deg, offset 0, d_6 = 0. -->
              <body name="rotor6" pos="0 0 0" quat="0.70710678118654757 -0.70710678118654757 0 0">
                <joint name="m6" class="rotor"/>
                <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
              </body>
              <body name="link6" pos="0 0 0" quat="0.70710678118654757 -0.70710678118654757 0 0">
                <joint name="j6" range="-6.2831853071795862 6.2831853071795862"/>
                <inertial pos="0 0 0.07" mass="0.6" diaginertia="0.0004 0.0004 0.0005"/>
                <geom name="flange" type="cylinder" fromto="0 0 0.05 0 0 0.062" size="0.035" material="steel"/>
                <geom name="tool" type="cylinder" fromto="0 0 0.062 0 0 0.08" size="0.012" material="steel"/>
                <geom name="tool_tip" type="sphere" pos="0 0 0.08" size="0.006" material="grey"/>
                <!-- Table 1's row i = 7: the tool centre, d = 85 mm along z_6. -->
                <site name="tcp" pos="0 0 0.085" size="0.008" rgba="0.1 0.6 0.95 1"/>
                <!-- The payload: a solid sphere of 50 mm radius centred on the tool centre; its mass
                     (and inertia, 2/5 m r^2) are set from plant.payload_kg at load. -->
                <body name="payload" pos="0 0 0.085">
                  <inertial pos="0 0 0" mass="1" diaginertia="0.001 0.001 0.001"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- The drives' torque: one motor actuator per rotor, ctrl = the joint-side motor torque (N m,
       motor torque x gear) that the drive's servo loop computed and limited (sim/ethercat/
       servo_loop.hpp); MuJoCo applies it unlimited, the drive's saturation being the only one. -->
  <actuator>
    <motor name="act1" joint="m1" gear="1" ctrllimited="false"/>
    <motor name="act2" joint="m2" gear="1" ctrllimited="false"/>
    <motor name="act3" joint="m3" gear="1" ctrllimited="false"/>
    <motor name="act4" joint="m4" gear="1" ctrllimited="false"/>
    <motor name="act5" joint="m5" gear="1" ctrllimited="false"/>
    <motor name="act6" joint="m6" gear="1" ctrllimited="false"/>
  </actuator>

  <!-- The reducers: per axis a spring-damper between rotor and link (tendon length m_i - j_i, the
       reducer's twist); stiffness and damping are the plant's (docs/robot-model.md). -->
  <tendon>
    <fixed name="twist1" stiffness="0" damping="0" springlength="0">
      <joint joint="m1" coef="1"/>
      <joint joint="j1" coef="-1"/>
    </fixed>
    <fixed name="twist2" stiffness="0" damping="0" springlength="0">
      <joint joint="m2" coef="1"/>
      <joint joint="j2" coef="-1"/>
    </fixed>
    <fixed name="twist3" stiffness="0" damping="0" springlength="0">
      <joint joint="m3" coef="1"/>
      <joint joint="j3" coef="-1"/>
    </fixed>
    <fixed name="twist4" stiffness="0" damping="0" springlength="0">
      <joint joint="m4" coef="1"/>
      <joint joint="j4" coef="-1"/>
    </fixed>
    <fixed name="twist5" stiffness="0" damping="0" springlength="0">
      <joint joint="m5" coef="1"/>
      <joint joint="j5" coef="-1"/>
    </fixed>
    <fixed name="twist6" stiffness="0" damping="0" springlength="0">
      <joint joint="m6" coef="1"/>
      <joint joint="j6" coef="-1"/>
    </fixed>
  </tendon>
</mujoco>
