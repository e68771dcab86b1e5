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
  centre of mass. Rotor armature = rotor inertia * gear ratio^2 with AC servo motors of 750 W
  (axes 1, 2), 400 W (axis 3), 200 W (axis 4), 100 W (axes 5, 6) and RV / harmonic reducers:
    axis       1        2        3        4        5        6
    J_rotor    1.0e-4   1.0e-4   0.30e-4  0.14e-4  0.06e-4  0.05e-4  kg m^2
    ratio      121      153      121      81       80       50
    armature   1.46     2.34     0.44     0.092    0.038    0.0125   kg m^2
  Joint damping stands for the reducers' viscous friction (wrist values from the tracking study in
  docs/simulation.md: 0.2-0.1 N m s/rad keep the uncompensated friction lag of the small servos
  below the paper's 1 mrad).

  Servos: one position servo per joint, force = KP (ctrl - q) - KV qdot (2.2.2 has no kv on
  <position>, hence <general ... biastype="affine">). KP, KV give a natural frequency of 45 Hz and
  critical damping for the effective inertia at the home pose (armature + links, from mj_fullM):
  KP = I w^2, KV = 2 I w, w = 2 pi 45 rad/s. The gains live only in <actuator> below (gainprm = KP,
  biasprm = 0 -KP -KV); mrtsltp::sim::Robot can override them at run time. A velocity feed-forward
  v goes through ctrl as q_target + (KV / KP) v. forcerange is the reducer's peak output torque.
  ctrl is not limited: the drives' software position limits are the drive emulation's.
-->
<mujoco model="mrtsltp_robot6">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false"/>
  <option timestep="0.001" integrator="implicit" gravity="0 0 -9.81">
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
    <body name="link1" pos="0 0 0" quat="1 0 0 0">
      <joint name="j1" range="-2.9670597283903604 2.9670597283903604" armature="1.46" damping="8"/>
      <inertial pos="0.04 0 -0.08" mass="12" diaginertia="0.11 0.11 0.09"/>
      <geom name="turret" type="cylinder" fromto="0 0 -0.3 0 0 -0.12" size="0.12"/>
      <geom name="shoulder_arm" type="capsule" fromto="0 0 -0.12 0.085 0 0" size="0.085"/>
      <geom name="j2_motor" class="motor" fromto="0.085 -0.15 0 0.085 0.11 0" size="0.075"/>

      <!-- Frame 2: a_1 = 85 mm, alpha_1 = -90 deg, offset -90 deg, d_2 = 0. -->
      <body name="link2" pos="0.085 0 0" quat="0.5 -0.5 -0.5 -0.5">
        <joint name="j2" range="-1.605702911834783 2.3561944901923448" armature="2.34" damping="8"/>
        <inertial pos="0.17 0 -0.07" mass="8" diaginertia="0.02 0.106 0.106"/>
        <geom name="upper_arm" type="capsule" fromto="0 0 -0.1 0.38 0 -0.1" size="0.06"/>
        <geom name="j3_motor" class="motor" fromto="0.38 0 -0.17 0.38 0 0.03" size="0.065"/>

        <!-- Frame 3: a_2 = 380 mm, alpha_2 = 0, offset 0, d_3 = 0. -->
        <body name="link3" pos="0.38 0 0" quat="1 0 0 0">
          <joint name="j3" range="-2.2514747350726849 2.0245819323134224" armature="0.44" damping="5"/>
          <inertial pos="0.07 0.08 0" mass="6" diaginertia="0.03 0.02 0.03"/>
          <geom name="elbow" type="capsule" fromto="0 0 0 0.085 0 0" size="0.07"/>
          <geom name="forearm_housing" type="capsule" fromto="0.085 -0.05 0 0.085 0.17 0" size="0.065"/>

          <!-- Frame 4 (wrist centre): a_3 = 85 mm, alpha_3 = -90 deg, offset 0, d_4 = 425 mm. -->
          <body name="link4" pos="0.085 0.425 0" quat="0.70710678118654757 -0.70710678118654757 0 0">
            <joint name="j4" range="-2.7925268031909272 2.7925268031909272" armature="0.092" damping="0.2"/>
            <inertial pos="0 0 -0.15" mass="3.5" diaginertia="0.028 0.028 0.0044"/>
            <geom name="forearm" type="capsule" fromto="0 0 -0.25 0 0 -0.07" size="0.05"/>
            <geom name="wrist_fork" type="capsule" fromto="0 0 -0.07 0 0 -0.02" size="0.05" material="grey"/>

            <!-- Frame 5: a_4 = 0, alpha_4 = 90 deg, offset 0, d_5 = 0. -->
            <body name="link5" pos="0 0 0" quat="0.70710678118654757 0.70710678118654757 0 0">
              <joint name="j5" range="-2.0943951023931953 2.0943951023931953" armature="0.038" damping="0.2"/>
              <inertial pos="0 0.02 0" mass="1.5" diaginertia="0.002 0.002 0.0015"/>
              <geom name="wrist" type="cylinder" fromto="0 0 -0.05 0 0 0.05" size="0.045"/>
              <geom name="wrist_nose" type="capsule" fromto="0 0 0 0 0.045 0" size="0.04"/>

              <!-- Frame 6 (flange): a_5 = 0, alpha_5 = -90 deg, offset 0, d_6 = 0. -->
              <body name="link6" pos="0 0 0" quat="0.70710678118654757 -0.70710678118654757 0 0">
                <joint name="j6" range="-6.2831853071795862 6.2831853071795862" armature="0.0125" damping="0.1"/>
                <inertial pos="0 0 0.07" mass="0.6" diaginertia="0.0004 0.0004 0.0005"/>
                <geom name="flange" type="cylinder" fromto="0 0 0.05 0 0 0.062" size="0.035" material="steel"/>
                <geom name="tool" type="cylinder" fromto="0 0 0.062 0 0 0.08" size="0.012" material="steel"/>
                <geom name="tool_tip" type="sphere" pos="0 0 0.08" size="0.006" material="grey"/>
                <!-- Table 1's row i = 7: the tool centre, d = 85 mm along z_6. -->
                <site name="tcp" pos="0 0 0.085" size="0.008" rgba="0.1 0.6 0.95 1"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- The servo gains, in one place (docs/robot-model.md, "Servo gains"): gainprm = KP,
       biasprm = 0 -KP -KV, KP in N m/rad, KV in N m s/rad. KP = I w^2, KV = 2 I w, w = 2 pi 45 rad/s,
       I = effective inertia at the home pose (armature + links, mj_fullM), kg m^2:
       2.99, 5.91, 1.32, 0.099, 0.0434, 0.013. -->
  <actuator>
    <general name="act1" joint="j1" gaintype="fixed" biastype="affine" gainprm="239000" biasprm="0 -239000 -1690" forcelimited="true" forcerange="-400 400"/>
    <general name="act2" joint="j2" gaintype="fixed" biastype="affine" gainprm="472500" biasprm="0 -472500 -3340" forcelimited="true" forcerange="-500 500"/>
    <general name="act3" joint="j3" gaintype="fixed" biastype="affine" gainprm="105500" biasprm="0 -105500 -746" forcelimited="true" forcerange="-250 250"/>
    <general name="act4" joint="j4" gaintype="fixed" biastype="affine" gainprm="7910" biasprm="0 -7910 -56" forcelimited="true" forcerange="-60 60"/>
    <general name="act5" joint="j5" gaintype="fixed" biastype="affine" gainprm="3470" biasprm="0 -3470 -24.5" forcelimited="true" forcerange="-60 60"/>
    <general name="act6" joint="j6" gaintype="fixed" biastype="affine" gainprm="1040" biasprm="0 -1040 -7.35" forcelimited="true" forcerange="-30 30"/>
  </actuator>
</mujoco>
