<!--
  fsmtool's 3D biped: a pelvis and a torso welded into one trunk, two legs of thigh, shank and foot;
  hips with three hinges (roll, flexion, yaw), knees with one, ankles with two (flexion, roll).

  Body: an adult of H = 1.75 m, M = 75 kg, from Winter, Biomechanics and Motor Control of Human Movement,
  4th ed. (2009): segment lengths as fractions of H (Fig. 4.1), mass fractions, centre-of-mass positions
  and radii of gyration (Table 4.1). Left is +y, forward is +x, up is +z.

    lengths [m]  thigh 0.245 H = 0.42875 (hip to knee)   shank 0.246 H = 0.4305 (knee to ankle)
                 ankle height 0.039 H = 0.06825           foot length 0.152 H = 0.266, width 0.055 H = 0.09625
                 hip joint height 0.530 H = 0.06825 + 0.4305 + 0.42875 = 0.9275 (the pelvis start z)
                 HAT (greater trochanter to glenohumeral joint) (0.818 - 0.530) H = 0.504
    masses [kg]  HAT 0.678 M = 50.85: pelvis 0.142 M = 10.65 (Winter's pelvis row, L4-L5 to greater
                 trochanter) + torso (0.678 - 0.142) M = 0.536 M = 40.2 (thorax, abdomen, head, arms)
                 thigh 0.100 M = 7.5   shank 0.0465 M = 3.4875   foot 0.0145 M = 1.0875   sum 75.0

  Hip joint centres at y = +-0.09: Winter's 0.191 H = 0.334 m is the hip breadth over the skin (the pelvis
  box's width); the joint centres lie inside it, 36 % of an inter-ASIS distance of ~0.25 m either side of
  the midline (the regression of Bell et al., 1990).

  Root: six joints in the pelvis (root_x, root_y, root_z slides; root_yaw, root_pitch, root_roll hinges)
  instead of a freejoint, so that the trunk's world yaw, pitch and roll are plain qpos entries (Euler
  angles yaw-pitch-roll, applied in that order) that the linear control law reads and gains multiply; a
  freejoint's quaternion is not linear in them. root_pitch turns about -y like every pitch hinge of
  fsmtool (positive leans back, conventions.md). The Euler chain is singular only at a pitch of +-90 deg,
  far past a fall. biped3d_free.xml is this body with one freejoint instead: fsmtool derives these three
  angles from its quaternion at every control step (fsmtool/body/free.py).

  Signs per joint (MuJoCo: positive turns counter-clockwise about the axis):
    hip_s, knee_s, ankle_s   about -y: hip > 0 thigh forward, knee < 0 bent, ankle > 0 toe up (both sides)
    hip_roll_s               about +x: > 0 moves the foot towards +y: abduction of the LEFT leg,
                             adduction of the RIGHT leg
    hip_yaw_s                about +z: > 0 turns the toe towards +y: external rotation (toe out) of the
                             LEFT leg, internal rotation of the RIGHT leg
    ankle_roll_s             about +x: > 0 lifts the foot's +y edge: eversion of the LEFT foot, inversion
                             of the RIGHT foot

  Joint ranges [rad] (human active ranges, rounded; the right leg is the left one mirrored):
    joint         left           right          meaning
    hip_roll      -0.5 .. 0.8    -0.8 .. 0.5    adduction 29 deg, abduction 46 deg
    hip           -0.5 .. 2.0    -0.5 .. 2.0    extension 29 deg, flexion 115 deg
    hip_yaw       -0.6 .. 0.8    -0.8 .. 0.6    internal rotation 34 deg, external 46 deg
    knee          -2.6 .. 0      -2.6 .. 0      flexion 149 deg, no hyper-extension
    ankle         -0.9 .. 0.6    -0.9 .. 0.6    plantar flexion 52 deg, dorsiflexion 34 deg
    ankle_roll    -0.6 .. 0.35   -0.35 .. 0.6   inversion 34 deg, eversion 20 deg

  Motor limits [N m] (gear 1, ctrlrange = torque): hip flexion +-400, hip roll +-300, hip yaw +-150,
  knee +-400, ankle +-250, ankle roll +-150. An adult's peak voluntary torques are of the order of
  250-300 N m in hip and knee extension, ~200 N m in plantar flexion, ~150 N m in hip abduction and well
  under 100 N m in hip rotation and foot inversion; the limits sit above these so that a stiff PD walker
  (whose torques peak at touch-down) has headroom, in the same proportion as biped2d's 500/300.

  Contacts: the floor is contype 1 / conaffinity 2, every biped geom contype 2 / conaffinity 1, so the
  biped touches the floor, terrain and balls but its parts never collide with each other: the legs may
  overlap each other and the arms (a leg crossing the midline passes through the other).

  Names that fsmtool binds (do not rename): the joints and motors above, the sites ankle_l / ankle_r, the
  sensors below, the camera follow.
-->
<mujoco model="biped3d">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" gravity="0 0 -9.81"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="0"/>
  </visual>

  <default>
    <!-- armature models the motors' rotor inertia; it also keeps stiff PD gains on the light feet
         stable at this timestep (kd dt / I < 2) -->
    <joint armature="0.05" damping="0"/>
    <geom contype="2" conaffinity="1" friction="1 0.005 0.0001" rgba="0.75 0.6 0.45 1"/>
    <motor ctrllimited="true" gear="1"/>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.95 0.97 1"
             width="64" height="64"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.85 0.88" rgb2="0.68 0.72 0.76"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="200 200" reflectance="0"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 -3 6" dir="0 0.4 -1" directional="true" castshadow="false"/>
    <geom name="floor" type="plane" size="200 200 0.1" material="grid" contype="1" conaffinity="2"
          rgba="1 1 1 1"/>

    <!-- the pelvis's origin is the midpoint of the hip joint centres, 0.9275 m up: with straight legs
         the soles (0.06825 below the ankles) are at z = 0 -->
    <body name="pelvis" pos="0 0 0.9275">
      <!-- trackcom: the camera keeps this offset from the walker's centre of mass and its world
           orientation; a three-quarter view from in front and from the walker's right (-y, the side
           biped2d's camera is on, so forward runs left to right on screen), looking at the centre of mass
           (~0.094 m above the pelvis origin): -z_cam = normalize((0.01, 0, 1.021) - (2.2, -3.2, 1.4275)) -->
      <camera name="follow" mode="trackcom" pos="2.2 -3.2 0.5"
              xyaxes="0.8252 0.5648 0 -0.0589 0.0860 0.9946"/>
      <joint name="root_x" type="slide" axis="1 0 0" armature="0"/>
      <joint name="root_y" type="slide" axis="0 1 0" armature="0"/>
      <joint name="root_z" type="slide" axis="0 0 1" armature="0"/>
      <joint name="root_yaw" type="hinge" axis="0 0 1" armature="0"/>
      <joint name="root_pitch" type="hinge" axis="0 -1 0" armature="0"/>
      <joint name="root_roll" type="hinge" axis="1 0 0" armature="0"/>
      <!-- pelvis: Winter's row (L4-L5 to greater trochanter) gives the mass and the centre of mass 0.105
           of the segment length below L4-L5 (0.895 above the trochanter), no radius of gyration. With
           L4-L5 taken at 0.59 H (iliac crest level, an estimate): length 0.06 H = 0.105 m, centre of mass
           0.895 * 0.105 = 0.0940 above the hip joints. Inertia of a uniform box of half sizes
           a, b, c = 0.09, 0.167, 0.07: Ixx = m/3 (b^2 + c^2) = 3.55 (0.02789 + 0.0049) = 0.1164,
           Iyy = m/3 (a^2 + c^2) = 3.55 (0.0081 + 0.0049) = 0.0462, Izz = m/3 (a^2 + b^2) = 0.1278 -->
      <inertial pos="0 0 0.094" mass="10.65" diaginertia="0.1164 0.0462 0.1278"/>
      <geom name="pelvis" type="box" pos="0 0 0.04" size="0.09 0.167 0.07" rgba="0.35 0.5 0.7 1"/>

      <!-- welded to the pelvis (no joint): one rigid trunk for control -->
      <body name="torso" pos="0 0 0">
        <!-- HAT centre of mass 0.626 of 0.504 m above the trochanters = 0.3155; the torso's own so that
             pelvis and torso together put it there: z = (50.85 * 0.3155 - 10.65 * 0.094) / 40.2 = 0.3742.
             HAT radius of gyration 0.496 * 0.504 = 0.2500, I_HAT = 50.85 * 0.2500^2 = 3.1777 about the
             transverse axes; minus the pelvis's and torso's parallel-axis terms
             10.65 (0.3155 - 0.094)^2 + 40.2 (0.3742 - 0.3155)^2 = 0.6611 and the pelvis's own inertia:
             Ixx = 3.1777 - 0.6611 - 0.1164 = 2.4002, Iyy = 3.1777 - 0.6611 - 0.0462 = 2.4705, so the
             welded trunk has Winter's HAT inertia in pitch and roll. Izz (yaw; Winter's table is planar)
             is estimated: trunk and head 32.7 kg as a 0.30 x 0.22 m box, 32.7 / 3 (0.15^2 + 0.11^2) = 0.38,
             plus the arms, 7.5 kg 0.2 m either side, 7.5 * 0.2^2 = 0.30: 0.68 -->
        <inertial pos="0 0 0.3742" mass="40.2" diaginertia="2.4002 2.4705 0.68"/>
        <geom name="torso" type="capsule" fromto="0 0 0.16 0 0 0.44" size="0.15" rgba="0.35 0.5 0.7 1"/>
        <geom name="head" type="sphere" pos="0 0 0.71" size="0.11" rgba="0.35 0.5 0.7 1"/>
        <geom name="arm_l" type="capsule" fromto="0 0.21 0.47 0 0.22 -0.06" size="0.04"
              rgba="0.35 0.5 0.7 1"/>
        <geom name="arm_r" type="capsule" fromto="0 -0.21 0.47 0 -0.22 -0.06" size="0.04"
              rgba="0.35 0.5 0.7 1"/>
      </body>

      <!-- legs: thigh centre of mass 0.433 * 0.42875 = 0.18565 below the hip, radius of gyration
           0.323 * 0.42875 = 0.13849, I = 7.5 * 0.13849^2 = 0.14384 (flexion and roll axes); Izz (about the
           thigh's length; not in Winter's table) of a solid cylinder of radius 0.07: 7.5 * 0.07^2 / 2 =
           0.0184. Shank: 0.433 * 0.4305 = 0.18641 below the knee, 0.302 * 0.4305 = 0.13001,
           I = 3.4875 * 0.13001^2 = 0.05895; Izz of radius 0.05: 3.4875 * 0.05^2 / 2 = 0.00436.
           Foot: heel 0.25 of the foot length (0.0665) behind the ankle, toe 0.1995 ahead, sole 0.06825
           below; metatarsal II head at 0.73 of the length from the heel (an estimate): 0.12768 ahead of
           the ankle. Winter's foot segment (ankle to metatarsal II head) is
           sqrt(0.12768^2 + 0.06825^2) = 0.14478 long, centre of mass at its middle (0.0638, -0.0341),
           radius of gyration 0.475 * 0.14478 = 0.06877, I = 1.0875 * 0.06877^2 = 0.00514 (used for the
           flexion and the vertical axes); Ixx (the foot's long axis) of a uniform box of half sizes
           0.048, 0.034: 1.0875 / 3 (0.048^2 + 0.034^2) = 0.00126. -->
      <body name="thigh_l" pos="0 0.09 0">
        <joint name="hip_roll_l" type="hinge" axis="1 0 0" range="-0.5 0.8"/>
        <joint name="hip_l" type="hinge" axis="0 -1 0" range="-0.5 2.0"/>
        <joint name="hip_yaw_l" type="hinge" axis="0 0 1" range="-0.6 0.8"/>
        <inertial pos="0 0 -0.18565" mass="7.5" diaginertia="0.14384 0.14384 0.0184"/>
        <geom name="thigh_l" type="capsule" fromto="0 0 -0.02 0 0 -0.40" size="0.07"/>
        <body name="shank_l" pos="0 0 -0.42875">
          <joint name="knee_l" type="hinge" axis="0 -1 0" range="-2.6 0"/>
          <inertial pos="0 0 -0.18641" mass="3.4875" diaginertia="0.05895 0.05895 0.00436"/>
          <geom name="shank_l" type="capsule" fromto="0 0 -0.02 0 0 -0.39" size="0.05"/>
          <body name="foot_l" pos="0 0 -0.4305">
            <joint name="ankle_l" type="hinge" axis="0 -1 0" range="-0.9 0.6"/>
            <joint name="ankle_roll_l" type="hinge" axis="1 0 0" range="-0.6 0.35"/>
            <site name="ankle_l" pos="0 0 0" size="0.02"/>
            <inertial pos="0.0638 0 -0.0341" mass="1.0875" diaginertia="0.00126 0.00514 0.00514"/>
            <geom name="foot_l" type="box" pos="0.0665 0 -0.034125" size="0.133 0.048125 0.034125"
                  rgba="0.3 0.3 0.3 1"/>
          </body>
        </body>
      </body>

      <body name="thigh_r" pos="0 -0.09 0">
        <joint name="hip_roll_r" type="hinge" axis="1 0 0" range="-0.8 0.5"/>
        <joint name="hip_r" type="hinge" axis="0 -1 0" range="-0.5 2.0"/>
        <joint name="hip_yaw_r" type="hinge" axis="0 0 1" range="-0.8 0.6"/>
        <inertial pos="0 0 -0.18565" mass="7.5" diaginertia="0.14384 0.14384 0.0184"/>
        <geom name="thigh_r" type="capsule" fromto="0 0 -0.02 0 0 -0.40" size="0.07"
              rgba="0.85 0.7 0.55 1"/>
        <body name="shank_r" pos="0 0 -0.42875">
          <joint name="knee_r" type="hinge" axis="0 -1 0" range="-2.6 0"/>
          <inertial pos="0 0 -0.18641" mass="3.4875" diaginertia="0.05895 0.05895 0.00436"/>
          <geom name="shank_r" type="capsule" fromto="0 0 -0.02 0 0 -0.39" size="0.05"
                rgba="0.85 0.7 0.55 1"/>
          <body name="foot_r" pos="0 0 -0.4305">
            <joint name="ankle_r" type="hinge" axis="0 -1 0" range="-0.9 0.6"/>
            <joint name="ankle_roll_r" type="hinge" axis="1 0 0" range="-0.35 0.6"/>
            <site name="ankle_r" pos="0 0 0" size="0.02"/>
            <inertial pos="0.0638 0 -0.0341" mass="1.0875" diaginertia="0.00126 0.00514 0.00514"/>
            <geom name="foot_r" type="box" pos="0.0665 0 -0.034125" size="0.133 0.048125 0.034125"
                  rgba="0.4 0.4 0.4 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="hip_roll_l" joint="hip_roll_l" ctrlrange="-300 300"/>
    <motor name="hip_l" joint="hip_l" ctrlrange="-400 400"/>
    <motor name="hip_yaw_l" joint="hip_yaw_l" ctrlrange="-150 150"/>
    <motor name="knee_l" joint="knee_l" ctrlrange="-400 400"/>
    <motor name="ankle_l" joint="ankle_l" ctrlrange="-250 250"/>
    <motor name="ankle_roll_l" joint="ankle_roll_l" ctrlrange="-150 150"/>
    <motor name="hip_roll_r" joint="hip_roll_r" ctrlrange="-300 300"/>
    <motor name="hip_r" joint="hip_r" ctrlrange="-400 400"/>
    <motor name="hip_yaw_r" joint="hip_yaw_r" ctrlrange="-150 150"/>
    <motor name="knee_r" joint="knee_r" ctrlrange="-400 400"/>
    <motor name="ankle_r" joint="ankle_r" ctrlrange="-250 250"/>
    <motor name="ankle_roll_r" joint="ankle_roll_r" ctrlrange="-150 150"/>
  </actuator>

  <sensor>
    <!-- contacts with anything in the world body (floor and terrain), never with a thrown ball -->
    <contact name="contact_foot_l" body1="foot_l" body2="world" data="found"/>
    <contact name="contact_foot_r" body1="foot_r" body2="world" data="found"/>
    <contact name="contact_pelvis" body1="pelvis" body2="world" data="found"/>
    <contact name="contact_torso" body1="torso" body2="world" data="found"/>
    <contact name="contact_thigh_l" body1="thigh_l" body2="world" data="found"/>
    <contact name="contact_thigh_r" body1="thigh_r" body2="world" data="found"/>
    <contact name="contact_shank_l" body1="shank_l" body2="world" data="found"/>
    <contact name="contact_shank_r" body1="shank_r" body2="world" data="found"/>
    <subtreecom name="com" body="pelvis"/>
    <subtreelinvel name="com_vel" body="pelvis"/>
    <framepos name="ankle_l" objtype="site" objname="ankle_l"/>
    <framepos name="ankle_r" objtype="site" objname="ankle_r"/>
  </sensor>
</mujoco>
