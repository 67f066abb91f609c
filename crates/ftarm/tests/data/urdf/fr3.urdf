<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (fr3.urdf); not a vendor file -->
<robot name="fr3">
  <link name="world"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="fr3_link0"/><origin xyz="0.5 -0.2 0.8" rpy="0 0 1.2"/></joint>
  <link name="fr3_link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint name="fr3_joint1" type="revolute"><parent link="fr3_link0"/><child link="fr3_link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.743699472037134" upper="2.743699472037134" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="fr3_link1"><visual><geometry><mesh filename="package://fr3/meshes/link1.dae"/></geometry></visual></link>
  <joint name="fr3_joint2" type="revolute"><parent link="fr3_link1"/><child link="fr3_link2"/><origin xyz="0.0 0.0 0.333" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-1.7837003155994249" upper="1.7837003155994249" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="fr3_link2"><visual><geometry><mesh filename="package://fr3/meshes/link2.dae"/></geometry></visual></link>
  <joint name="fr3_joint3" type="revolute"><parent link="fr3_link2"/><child link="fr3_link3"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.900700564900284" upper="2.900700564900284" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="fr3_link3"><visual><geometry><mesh filename="package://fr3/meshes/link3.dae"/></geometry></visual></link>
  <joint name="fr3_joint4" type="revolute"><parent link="fr3_link3"/><child link="fr3_link4"/><origin xyz="0.0825 0.0 0.316" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.0421001595798565" upper="-0.1518000116922068" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="fr3_link4"><visual><geometry><mesh filename="package://fr3/meshes/link4.dae"/></geometry></visual></link>
  <joint name="fr3_joint5" type="revolute"><parent link="fr3_link4"/><child link="fr3_link5"/><origin xyz="-0.0825 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.806499909182394" upper="2.806499909182394" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="fr3_link5"><visual><geometry><mesh filename="package://fr3/meshes/link5.dae"/></geometry></visual></link>
  <joint name="fr3_joint6" type="revolute"><parent link="fr3_link5"/><child link="fr3_link6"/><origin xyz="0.0 0.0 0.3839999999999999" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="0.544500838720183" upper="4.516899886856561" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="fr3_link6"><visual><geometry><mesh filename="package://fr3/meshes/link6.dae"/></geometry></visual></link>
  <joint name="fr3_joint7" type="revolute"><parent link="fr3_link6"/><child link="fr3_link7"/><origin xyz="0.088 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.0158992768489177" upper="3.0158992768489177" effort="87" velocity="2.175"/> <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/></joint>
  <link name="fr3_link7"><visual><geometry><mesh filename="package://fr3/meshes/link7.dae"/></geometry></visual></link>
  <joint name="fr3_flange_joint" type="fixed"><parent link="fr3_link7"/><child link="fr3_flange"/><origin xyz="0.0 0.0 0.10699999999999998" rpy="0.0 0.0 0.0"/></joint>
  <link name="fr3_flange"/>
  <joint name="fr3_hand_joint" type="fixed"><parent link="fr3_flange"/><child link="fr3_hand"/><origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/></joint>
  <link name="fr3_hand"/>
  <joint name="fr3_hand_tcp_joint" type="fixed"><parent link="fr3_hand"/><child link="fr3_hand_tcp"/><origin xyz="0 0 0.1034" rpy="0 0 0"/></joint>
  <link name="fr3_hand_tcp"/>
  <joint name="fr3_finger_joint_left" type="prismatic"><parent link="fr3_hand"/><child link="fr3_leftfinger"/><origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="100" velocity="0.2"/></joint>
  <link name="fr3_leftfinger"/>
  <joint name="fr3_finger_joint_right" type="prismatic"><parent link="fr3_hand"/><child link="fr3_rightfinger"/><origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="100" velocity="0.2"/><mimic joint="fr3_finger_joint_left"/></joint>
  <link name="fr3_rightfinger"/>
  <joint name="fr3_camera_joint" type="fixed"><parent link="fr3_link3"/><child link="fr3_camera"/><origin xyz="0.05 0 0.1" rpy="0 1.5707963267948966 0"/></joint>
  <link name="fr3_camera"/>
</robot>
