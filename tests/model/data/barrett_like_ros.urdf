<?xml version="1.0"?>
<!-- The Barrett-like hand of barrett_like.urdf written in the usual ROS style: each finger base turned by an
     rpy (roll 90 deg, yaw the azimuth), joint axes along z of their link frames, the phalanges along x,
     meshes for the looks. URDF writes the angles as decimals (1.5708, 2.2143), which are not the exact
     angles; barrett_like_ros_side.toml declares what they mean (angles = {...}), so the import is exact. -->
<robot name="barrett_like_ros">
  <link name="palm">
    <visual><geometry><mesh filename="package://barrett_like/meshes/link.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://barrett_like/meshes/link.stl"/></geometry></collision>
  </link>
  <link name="f1_proximal">
    <visual><geometry><mesh filename="package://barrett_like/meshes/link.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://barrett_like/meshes/link.stl"/></geometry></collision>
  </link>
  <link name="f1_distal">
    <collision name="pad_1">
      <origin xyz="1 -0.1 0" rpy="0 0 0"/>
      <geometry><box size="2 0.2 0.2"/></geometry>
    </collision>
    <visual><geometry><mesh filename="package://barrett_like/meshes/link.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://barrett_like/meshes/link.stl"/></geometry></collision>
  </link>
  <joint name="theta_1_1" type="revolute">
    <parent link="palm"/>
    <child link="f1_proximal"/>
    <origin xyz="2 0.5 0" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.44" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_1" type="revolute">
    <parent link="f1_proximal"/>
    <child link="f1_distal"/>
    <origin xyz="3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.44" effort="10" velocity="1"/>
  </joint>
  <link name="f2_proximal">
    <visual><geometry><mesh filename="package://barrett_like/meshes/link.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://barrett_like/meshes/link.stl"/></geometry></collision>
  </link>
  <link name="f2_distal">
    <collision name="tip_2">
      <origin xyz="1.75 0 0"/>
      <geometry><sphere radius="0.25"/></geometry>
    </collision>
    <visual><geometry><mesh filename="package://barrett_like/meshes/link.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://barrett_like/meshes/link.stl"/></geometry></collision>
  </link>
  <joint name="theta_1_2" type="revolute">
    <parent link="palm"/>
    <child link="f2_proximal"/>
    <origin xyz="-1.6 1.3 0" rpy="1.5708 0 2.2143"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.44" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_2" type="revolute">
    <parent link="f2_proximal"/>
    <child link="f2_distal"/>
    <origin xyz="3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.44" effort="10" velocity="1"/>
  </joint>
  <link name="f3_proximal">
    <visual><geometry><mesh filename="package://barrett_like/meshes/link.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://barrett_like/meshes/link.stl"/></geometry></collision>
  </link>
  <link name="f3_distal">
    <collision name="tip_3">
      <origin xyz="1.75 0 0"/>
      <geometry><sphere radius="0.25"/></geometry>
    </collision>
    <visual><geometry><mesh filename="package://barrett_like/meshes/link.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://barrett_like/meshes/link.stl"/></geometry></collision>
  </link>
  <joint name="theta_1_3" type="revolute">
    <parent link="palm"/>
    <child link="f3_proximal"/>
    <origin xyz="-0.8 -1.9 0" rpy="1.5708 0 -2.2143"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.44" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_3" type="revolute">
    <parent link="f3_proximal"/>
    <child link="f3_distal"/>
    <origin xyz="3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.44" effort="10" velocity="1"/>
  </joint>
  <transmission name="t_m_1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_1"><mechanicalReduction>25</mechanicalReduction></joint>
    <joint name="theta_2_1"><mechanicalReduction>25</mechanicalReduction></joint>
    <actuator name="m_1"/>
  </transmission>
  <transmission name="t_m_2">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_2"><mechanicalReduction>25</mechanicalReduction></joint>
    <joint name="theta_2_2"><mechanicalReduction>25</mechanicalReduction></joint>
    <actuator name="m_2"/>
  </transmission>
  <transmission name="t_m_3">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_3"><mechanicalReduction>25</mechanicalReduction></joint>
    <joint name="theta_2_3"><mechanicalReduction>25</mechanicalReduction></joint>
    <actuator name="m_3"/>
  </transmission>
</robot>
