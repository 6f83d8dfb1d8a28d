<?xml version="1.0"?>
<!-- A Robotiq-like three-finger underactuated gripper (illustrative dimensions; derivations/robotiq_like.toml).
     Link frames are parallel to the palm frame (rpy = 0, exact); the joint axes give the finger planes.
     The worm drives, which URDF cannot express, come from the side file robotiq_like_side.toml or the mechanism flags. -->
<robot name="robotiq_like">
  <link name="palm"/>
  <link name="f1_proximal">
    <visual><geometry><mesh filename="package://hand/meshes/proximal.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://hand/meshes/proximal.stl"/></geometry></collision>
  </link>
  <link name="f1_medial"/>
  <link name="f1_distal">
    <collision name="tip_1">
      <origin xyz="-0.75 0 0"/>
      <geometry><sphere radius="0.25"/></geometry>
    </collision>
  </link>
  <joint name="theta_1_1" type="revolute">
    <parent link="palm"/>
    <child link="f1_proximal"/>
    <origin xyz="-2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_1" type="revolute">
    <parent link="f1_proximal"/>
    <child link="f1_medial"/>
    <origin xyz="-3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_3_1" type="revolute">
    <parent link="f1_medial"/>
    <child link="f1_distal"/>
    <origin xyz="-2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="f2_mount"/>
  <joint name="scissor_2" type="fixed">
    <parent link="palm"/>
    <child link="f2_mount"/>
    <origin xyz="2 1 0" rpy="0 0 0"/>
  </joint>
  <link name="f2_proximal"/>
  <link name="f2_medial"/>
  <link name="f2_distal">
    <collision name="tip_2">
      <origin xyz="0.75 0 0"/>
      <geometry><sphere radius="0.25"/></geometry>
    </collision>
  </link>
  <joint name="theta_1_2" type="revolute">
    <parent link="f2_mount"/>
    <child link="f2_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_2" type="revolute">
    <parent link="f2_proximal"/>
    <child link="f2_medial"/>
    <origin xyz="3 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_3_2" type="revolute">
    <parent link="f2_medial"/>
    <child link="f2_distal"/>
    <origin xyz="2 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="f3_mount"/>
  <joint name="scissor_3" type="fixed">
    <parent link="palm"/>
    <child link="f3_mount"/>
    <origin xyz="2 -1 0" rpy="0 0 0"/>
  </joint>
  <link name="f3_proximal"/>
  <link name="f3_medial"/>
  <link name="f3_distal">
    <collision name="tip_3">
      <origin xyz="0.75 0 0"/>
      <geometry><sphere radius="0.25"/></geometry>
    </collision>
  </link>
  <joint name="theta_1_3" type="revolute">
    <parent link="f3_mount"/>
    <child link="f3_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_2_3" type="revolute">
    <parent link="f3_proximal"/>
    <child link="f3_medial"/>
    <origin xyz="3 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="theta_3_3" type="revolute">
    <parent link="f3_medial"/>
    <child link="f3_distal"/>
    <origin xyz="2 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <transmission name="t_a_1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_1">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
    </joint>
    <joint name="theta_2_1">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>0.5</mechanicalReduction>
    </joint>
    <joint name="theta_3_1">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>0.25</mechanicalReduction>
    </joint>
    <actuator name="a_1"/>
  </transmission>
  <transmission name="t_a_2">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_2">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
    </joint>
    <joint name="theta_2_2">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>0.5</mechanicalReduction>
    </joint>
    <joint name="theta_3_2">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>0.25</mechanicalReduction>
    </joint>
    <actuator name="a_2"/>
  </transmission>
  <transmission name="t_a_3">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta_1_3">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
    </joint>
    <joint name="theta_2_3">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>0.5</mechanicalReduction>
    </joint>
    <joint name="theta_3_3">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
      <mechanicalReduction>0.25</mechanicalReduction>
    </joint>
    <actuator name="a_3"/>
  </transmission>
</robot>
