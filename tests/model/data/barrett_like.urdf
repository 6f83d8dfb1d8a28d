<?xml version="1.0"?>
<!-- A Barrett-like hand (illustrative dimensions; derivations/barrett_like.toml), spread joint left out.
     Link frames are parallel to the palm frame (rpy = 0); the joint axes (sin a, -cos a, 0) give the finger planes at
     azimuths a = 0 and 2 atan(+-2). The worm drives come from barrett_like_side.toml and the mechanism flags. -->
<robot name="barrett_like">
  <link name="palm"/>
  <link name="f1_proximal"/>
  <link name="f1_distal">
    <collision name="pad_1">
      <origin xyz="1 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="2 0.2 0.2"/></geometry>
    </collision>
  </link>
  <joint name="theta_1_1" type="revolute">
    <parent link="palm"/>
    <child link="f1_proximal"/>
    <origin xyz="2 0.5 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_1" type="revolute">
    <parent link="f1_proximal"/>
    <child link="f1_distal"/>
    <origin xyz="3 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="f2_proximal"/>
  <link name="f2_distal">
    <collision name="tip_2">
      <origin xyz="-1.05 1.4 0"/>
      <geometry><sphere radius="0.25"/></geometry>
    </collision>
  </link>
  <joint name="theta_1_2" type="revolute">
    <parent link="palm"/>
    <child link="f2_proximal"/>
    <origin xyz="-1.6 1.3 0" rpy="0 0 0"/>
    <axis xyz="0.8 0.6 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_2" type="revolute">
    <parent link="f2_proximal"/>
    <child link="f2_distal"/>
    <origin xyz="-1.8 2.4 0" rpy="0 0 0"/>
    <axis xyz="0.8 0.6 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="f3_proximal"/>
  <link name="f3_distal">
    <collision name="tip_3">
      <origin xyz="-1.05 -1.4 0"/>
      <geometry><sphere radius="0.25"/></geometry>
    </collision>
  </link>
  <joint name="theta_1_3" type="revolute">
    <parent link="palm"/>
    <child link="f3_proximal"/>
    <origin xyz="-0.8 -1.9 0" rpy="0 0 0"/>
    <axis xyz="-0.8 0.6 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_3" type="revolute">
    <parent link="f3_proximal"/>
    <child link="f3_distal"/>
    <origin xyz="-1.8 -2.4 0" rpy="0 0 0"/>
    <axis xyz="-0.8 0.6 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <transmission name="t_m_1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_1">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>25</mechanicalReduction>
    </joint>
    <joint name="theta_2_1">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>25</mechanicalReduction>
    </joint>
    <actuator name="m_1"/>
  </transmission>
  <transmission name="t_m_2">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_2">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>25</mechanicalReduction>
    </joint>
    <joint name="theta_2_2">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>25</mechanicalReduction>
    </joint>
    <actuator name="m_2"/>
  </transmission>
  <transmission name="t_m_3">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_3">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>25</mechanicalReduction>
    </joint>
    <joint name="theta_2_3">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>25</mechanicalReduction>
    </joint>
    <actuator name="m_3"/>
  </transmission>
</robot>
