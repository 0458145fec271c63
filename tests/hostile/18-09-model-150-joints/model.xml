<mujoco model="biped2d">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" gravity="0 0 -9.81"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="0"/>
  </visual>

  <default>
        <joint armature="0.05" damping="0"/>
        <geom contype="2" conaffinity="1" friction="1 0.005 0.0001" rgba="0.75 0.6 0.45 1"/>
    <motor ctrllimited="true"/>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.95 0.97 1"
             width="64" height="64"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.85 0.88" rgb2="0.68 0.72 0.76"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="40 4" reflectance="0"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 -3 6" dir="0 0.4 -1" directional="true" castshadow="false"/>
    <geom name="floor" type="plane" size="100 2 0.1" material="grid" contype="1" conaffinity="2"
          rgba="1 1 1 1"/>

    <body name="torso" pos="0 0 0.95">
      <camera name="follow" mode="trackcom" pos="0 -4 0.1" xyaxes="1 0 0 0 0 1"/>
      <joint name="root_x" type="slide" axis="1 0 0" armature="0"/>
      <joint name="root_z" type="slide" axis="0 0 1" armature="0"/>
      <joint name="root_pitch" type="hinge" axis="0 -1 0" armature="0"/>
      <inertial pos="0 0 0.24" mass="70" diaginertia="1.6 1.6 0.4"/>
      <geom name="torso" type="capsule" fromto="0 0 0.08 0 0 0.52" size="0.12" rgba="0.35 0.5 0.7 1"/>

      <body name="thigh_l" pos="0 0.1 0">
        <joint name="hip_l" type="hinge" axis="0 -1 0" range="-1.2 2.2"/>
        <inertial pos="0 0 -0.225" mass="5" diaginertia="0.085 0.085 0.01"/>
        <geom name="thigh_l" type="capsule" fromto="0 0 -0.02 0 0 -0.43" size="0.05"/>
        <body name="shank_l" pos="0 0 -0.45">
          <joint name="knee_l" type="hinge" axis="0 -1 0" range="-2.6 0"/>
          <inertial pos="0 0 -0.225" mass="4" diaginertia="0.068 0.068 0.005"/>
          <geom name="shank_l" type="capsule" fromto="0 0 -0.02 0 0 -0.41" size="0.04"/>
          <body name="foot_l" pos="0 0 -0.45">
            <joint name="ankle_l" type="hinge" axis="0 -1 0" range="-0.9 0.9"/>
            <site name="ankle_l" pos="0 0 0" size="0.02"/>
            <inertial pos="0.05 0 -0.03" mass="1" diaginertia="0.004 0.004 0.004"/>
            <geom name="foot_l" type="box" pos="0.05 0 -0.03" size="0.1 0.05 0.02" rgba="0.3 0.3 0.3 1"/>
          </body>
        </body>
      </body>

      <body name="thigh_r" pos="0 -0.1 0">
        <joint name="hip_r" type="hinge" axis="0 -1 0" range="-1.2 2.2"/>
        <inertial pos="0 0 -0.225" mass="5" diaginertia="0.085 0.085 0.01"/>
        <geom name="thigh_r" type="capsule" fromto="0 0 -0.02 0 0 -0.43" size="0.05"
              rgba="0.85 0.7 0.55 1"/>
        <body name="shank_r" pos="0 0 -0.45">
          <joint name="knee_r" type="hinge" axis="0 -1 0" range="-2.6 0"/>
          <inertial pos="0 0 -0.225" mass="4" diaginertia="0.068 0.068 0.005"/>
          <geom name="shank_r" type="capsule" fromto="0 0 -0.02 0 0 -0.41" size="0.04"
                rgba="0.85 0.7 0.55 1"/>
          <body name="foot_r" pos="0 0 -0.45">
            <joint name="ankle_r" type="hinge" axis="0 -1 0" range="-0.9 0.9"/>
            <site name="ankle_r" pos="0 0 0" size="0.02"/>
            <inertial pos="0.05 0 -0.03" mass="1" diaginertia="0.004 0.004 0.004"/>
            <geom name="foot_r" type="box" pos="0.05 0 -0.03" size="0.1 0.05 0.02" rgba="0.4 0.4 0.4 1"/>
          </body>
        </body>
      </body>
    </body>
  <body name="x0" pos="0 5 1"><joint name="xj0" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x1" pos="1 5 1"><joint name="xj1" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x2" pos="2 5 1"><joint name="xj2" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x3" pos="3 5 1"><joint name="xj3" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x4" pos="4 5 1"><joint name="xj4" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x5" pos="5 5 1"><joint name="xj5" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x6" pos="6 5 1"><joint name="xj6" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x7" pos="7 5 1"><joint name="xj7" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x8" pos="8 5 1"><joint name="xj8" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x9" pos="9 5 1"><joint name="xj9" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x10" pos="10 5 1"><joint name="xj10" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x11" pos="11 5 1"><joint name="xj11" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x12" pos="12 5 1"><joint name="xj12" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x13" pos="13 5 1"><joint name="xj13" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x14" pos="14 5 1"><joint name="xj14" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x15" pos="15 5 1"><joint name="xj15" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x16" pos="16 5 1"><joint name="xj16" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x17" pos="17 5 1"><joint name="xj17" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x18" pos="18 5 1"><joint name="xj18" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x19" pos="19 5 1"><joint name="xj19" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x20" pos="20 5 1"><joint name="xj20" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x21" pos="21 5 1"><joint name="xj21" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x22" pos="22 5 1"><joint name="xj22" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x23" pos="23 5 1"><joint name="xj23" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x24" pos="24 5 1"><joint name="xj24" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x25" pos="25 5 1"><joint name="xj25" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x26" pos="26 5 1"><joint name="xj26" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x27" pos="27 5 1"><joint name="xj27" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x28" pos="28 5 1"><joint name="xj28" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x29" pos="29 5 1"><joint name="xj29" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x30" pos="30 5 1"><joint name="xj30" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x31" pos="31 5 1"><joint name="xj31" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x32" pos="32 5 1"><joint name="xj32" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x33" pos="33 5 1"><joint name="xj33" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x34" pos="34 5 1"><joint name="xj34" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x35" pos="35 5 1"><joint name="xj35" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x36" pos="36 5 1"><joint name="xj36" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x37" pos="37 5 1"><joint name="xj37" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x38" pos="38 5 1"><joint name="xj38" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x39" pos="39 5 1"><joint name="xj39" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x40" pos="40 5 1"><joint name="xj40" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x41" pos="41 5 1"><joint name="xj41" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x42" pos="42 5 1"><joint name="xj42" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x43" pos="43 5 1"><joint name="xj43" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x44" pos="44 5 1"><joint name="xj44" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x45" pos="45 5 1"><joint name="xj45" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x46" pos="46 5 1"><joint name="xj46" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x47" pos="47 5 1"><joint name="xj47" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x48" pos="48 5 1"><joint name="xj48" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x49" pos="49 5 1"><joint name="xj49" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x50" pos="50 5 1"><joint name="xj50" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x51" pos="51 5 1"><joint name="xj51" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x52" pos="52 5 1"><joint name="xj52" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x53" pos="53 5 1"><joint name="xj53" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x54" pos="54 5 1"><joint name="xj54" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x55" pos="55 5 1"><joint name="xj55" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x56" pos="56 5 1"><joint name="xj56" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x57" pos="57 5 1"><joint name="xj57" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x58" pos="58 5 1"><joint name="xj58" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x59" pos="59 5 1"><joint name="xj59" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x60" pos="60 5 1"><joint name="xj60" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x61" pos="61 5 1"><joint name="xj61" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x62" pos="62 5 1"><joint name="xj62" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x63" pos="63 5 1"><joint name="xj63" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x64" pos="64 5 1"><joint name="xj64" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x65" pos="65 5 1"><joint name="xj65" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x66" pos="66 5 1"><joint name="xj66" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x67" pos="67 5 1"><joint name="xj67" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x68" pos="68 5 1"><joint name="xj68" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x69" pos="69 5 1"><joint name="xj69" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x70" pos="70 5 1"><joint name="xj70" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x71" pos="71 5 1"><joint name="xj71" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x72" pos="72 5 1"><joint name="xj72" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x73" pos="73 5 1"><joint name="xj73" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x74" pos="74 5 1"><joint name="xj74" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x75" pos="75 5 1"><joint name="xj75" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x76" pos="76 5 1"><joint name="xj76" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x77" pos="77 5 1"><joint name="xj77" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x78" pos="78 5 1"><joint name="xj78" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x79" pos="79 5 1"><joint name="xj79" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x80" pos="80 5 1"><joint name="xj80" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x81" pos="81 5 1"><joint name="xj81" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x82" pos="82 5 1"><joint name="xj82" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x83" pos="83 5 1"><joint name="xj83" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x84" pos="84 5 1"><joint name="xj84" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x85" pos="85 5 1"><joint name="xj85" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x86" pos="86 5 1"><joint name="xj86" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x87" pos="87 5 1"><joint name="xj87" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x88" pos="88 5 1"><joint name="xj88" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x89" pos="89 5 1"><joint name="xj89" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x90" pos="90 5 1"><joint name="xj90" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x91" pos="91 5 1"><joint name="xj91" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x92" pos="92 5 1"><joint name="xj92" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x93" pos="93 5 1"><joint name="xj93" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x94" pos="94 5 1"><joint name="xj94" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x95" pos="95 5 1"><joint name="xj95" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x96" pos="96 5 1"><joint name="xj96" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x97" pos="97 5 1"><joint name="xj97" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x98" pos="98 5 1"><joint name="xj98" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x99" pos="99 5 1"><joint name="xj99" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x100" pos="100 5 1"><joint name="xj100" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x101" pos="101 5 1"><joint name="xj101" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x102" pos="102 5 1"><joint name="xj102" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x103" pos="103 5 1"><joint name="xj103" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x104" pos="104 5 1"><joint name="xj104" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x105" pos="105 5 1"><joint name="xj105" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x106" pos="106 5 1"><joint name="xj106" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x107" pos="107 5 1"><joint name="xj107" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x108" pos="108 5 1"><joint name="xj108" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x109" pos="109 5 1"><joint name="xj109" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x110" pos="110 5 1"><joint name="xj110" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x111" pos="111 5 1"><joint name="xj111" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x112" pos="112 5 1"><joint name="xj112" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x113" pos="113 5 1"><joint name="xj113" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x114" pos="114 5 1"><joint name="xj114" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x115" pos="115 5 1"><joint name="xj115" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x116" pos="116 5 1"><joint name="xj116" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x117" pos="117 5 1"><joint name="xj117" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x118" pos="118 5 1"><joint name="xj118" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x119" pos="119 5 1"><joint name="xj119" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x120" pos="120 5 1"><joint name="xj120" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x121" pos="121 5 1"><joint name="xj121" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x122" pos="122 5 1"><joint name="xj122" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x123" pos="123 5 1"><joint name="xj123" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x124" pos="124 5 1"><joint name="xj124" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x125" pos="125 5 1"><joint name="xj125" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x126" pos="126 5 1"><joint name="xj126" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x127" pos="127 5 1"><joint name="xj127" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x128" pos="128 5 1"><joint name="xj128" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x129" pos="129 5 1"><joint name="xj129" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x130" pos="130 5 1"><joint name="xj130" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x131" pos="131 5 1"><joint name="xj131" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x132" pos="132 5 1"><joint name="xj132" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x133" pos="133 5 1"><joint name="xj133" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x134" pos="134 5 1"><joint name="xj134" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x135" pos="135 5 1"><joint name="xj135" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x136" pos="136 5 1"><joint name="xj136" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x137" pos="137 5 1"><joint name="xj137" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x138" pos="138 5 1"><joint name="xj138" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x139" pos="139 5 1"><joint name="xj139" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x140" pos="140 5 1"><joint name="xj140" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x141" pos="141 5 1"><joint name="xj141" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x142" pos="142 5 1"><joint name="xj142" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x143" pos="143 5 1"><joint name="xj143" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x144" pos="144 5 1"><joint name="xj144" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x145" pos="145 5 1"><joint name="xj145" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x146" pos="146 5 1"><joint name="xj146" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x147" pos="147 5 1"><joint name="xj147" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x148" pos="148 5 1"><joint name="xj148" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
<body name="x149" pos="149 5 1"><joint name="xj149" axis="0 1 0"/><geom size="0.05" mass="1"/></body>
  </worldbody>

  <actuator>
    <motor name="hip_l" joint="hip_l" ctrlrange="-500 500"/>
    <motor name="hip_r" joint="hip_r" ctrlrange="-500 500"/>
    <motor name="knee_l" joint="knee_l" ctrlrange="-500 500"/>
    <motor name="knee_r" joint="knee_r" ctrlrange="-500 500"/>
    <motor name="ankle_l" joint="ankle_l" ctrlrange="-300 300"/>
    <motor name="ankle_r" joint="ankle_r" ctrlrange="-300 300"/>
  </actuator>

  <sensor>
        <contact name="contact_foot_l" body1="foot_l" body2="world" data="found"/>
    <contact name="contact_foot_r" body1="foot_r" body2="world" data="found"/>
    <contact name="contact_torso" body1="torso" body2="world" data="found"/>
    <contact name="contact_thigh_l" body1="thigh_l" body2="world" data="found"/>
    <contact name="contact_thigh_r" body1="thigh_r" body2="world" data="found"/>
    <contact name="contact_shank_l" body1="shank_l" body2="world" data="found"/>
    <contact name="contact_shank_r" body1="shank_r" body2="world" data="found"/>
    <subtreecom name="com" body="torso"/>
    <subtreelinvel name="com_vel" body="torso"/>
    <framepos name="ankle_l" objtype="site" objname="ankle_l"/>
    <framepos name="ankle_r" objtype="site" objname="ankle_r"/>
  </sensor>
</mujoco>
