<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (xarm7.urdf); not a vendor file -->
<robot name="xarm7">
  <link name="link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint name="joint1" type="revolute"><parent link="link0"/><child link="link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="link1"><visual><geometry><mesh filename="package://arm/meshes/link1.dae"/></geometry></visual></link>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.0 0.0 0.267" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.05899982516275" upper="2.0944003383809515" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="link2"><visual><geometry><mesh filename="package://arm/meshes/link2.dae"/></geometry></visual></link>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="link3"><visual><geometry><mesh filename="package://arm/meshes/link3.dae"/></geometry></visual></link>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0.0525 0.0 0.29300000000000004" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-0.19197923640236825" upper="3.9269995436335012" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="link4"><visual><geometry><mesh filename="package://arm/meshes/link4.dae"/></geometry></visual></link>
  <joint name="joint5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0.07750000000000001 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="link5"><visual><geometry><mesh filename="package://arm/meshes/link5.dae"/></geometry></visual></link>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0.0 0.0 0.3425" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-1.6929693744344996" upper="3.141592653589793" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="link6"><visual><geometry><mesh filename="package://arm/meshes/link6.dae"/></geometry></visual></link>
  <joint name="joint7" type="revolute"><parent link="link6"/><child link="link7"/><origin xyz="0.07600000000000001 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="link7"><visual><geometry><mesh filename="package://arm/meshes/link7.dae"/></geometry></visual></link>
  <joint name="flange_joint" type="fixed"><parent link="link7"/><child link="flange"/><origin xyz="0.0 0.0 0.097" rpy="0.0 0.0 0.0"/></joint>
  <link name="flange"/>
  <ros2_control name="UFRobotSystemHardware" type="system"><hardware><plugin>uf_robot_hardware/UFRobotSystemHardware</plugin></hardware><joint name="joint1"><command_interface name="position"/></joint></ros2_control>
  <transmission name="tran1"><type>transmission_interface/SimpleTransmission</type><joint name="joint1"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint></transmission>
  <gazebo reference="link1"><material>Gazebo/White</material></gazebo>
</robot>
