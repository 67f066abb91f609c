<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (iiwa14.urdf); not a vendor file -->
<robot name="iiwa14" xmlns:drake="http://drake.mit.edu">
  <link name="iiwa_link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint drake:acceleration="8.57" name="iiwa_joint1" type="revolute"><parent link="iiwa_link0"/><child link="iiwa_link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 1.4250428295126172"/><axis xyz="0 0 1"/><limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="87" velocity="2.175"/></joint>
  <link name="iiwa_link1"><visual><geometry><mesh filename="package://iiwa/meshes/link1.dae"/></geometry></visual></link>
  <joint drake:acceleration="8.57" name="iiwa_joint2" type="revolute"><parent link="iiwa_link1"/><child link="iiwa_link2"/><origin xyz="0.0 0.0 0.36" rpy="-1.5707963267948966 0.8810417180437451 -1.4250428295126172"/><axis xyz="0 0 1"/><limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="87" velocity="2.175"/></joint>
  <link name="iiwa_link2"><visual><geometry><mesh filename="package://iiwa/meshes/link2.dae"/></geometry></visual></link>
  <joint drake:acceleration="8.57" name="iiwa_joint3" type="revolute"><parent link="iiwa_link2"/><child link="iiwa_link3"/><origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.1293397453942352 2.260550935546048"/><axis xyz="0 0 1"/><limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="87" velocity="2.175"/></joint>
  <link name="iiwa_link3"><visual><geometry><mesh filename="package://iiwa/meshes/link3.dae"/></geometry></visual></link>
  <joint drake:acceleration="8.57" name="iiwa_joint4" type="revolute"><parent link="iiwa_link3"/><child link="iiwa_link4"/><origin xyz="0.0 0.0 0.42000000000000004" rpy="-1.5707963267948966 0.8217245842187273 0.12933974539423526"/><axis xyz="0 0 1"/><limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="87" velocity="2.175"/></joint>
  <link name="iiwa_link4"><visual><geometry><mesh filename="package://iiwa/meshes/link4.dae"/></geometry></visual></link>
  <joint drake:acceleration="8.57" name="iiwa_joint5" type="revolute"><parent link="iiwa_link4"/><child link="iiwa_link5"/><origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.8796952285977797 2.319868069371066"/><axis xyz="0 0 1"/><limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="87" velocity="2.175"/></joint>
  <link name="iiwa_link5"><visual><geometry><mesh filename="package://iiwa/meshes/link5.dae"/></geometry></visual></link>
  <joint drake:acceleration="8.57" name="iiwa_joint6" type="revolute"><parent link="iiwa_link5"/><child link="iiwa_link6"/><origin xyz="0.0 0.0 0.40000000000000013" rpy="1.5707963267948966 -0.5617830033791852 2.2618974249920134"/><axis xyz="0 0 1"/><limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="87" velocity="2.175"/></joint>
  <link name="iiwa_link6"><visual><geometry><mesh filename="package://iiwa/meshes/link6.dae"/></geometry></visual></link>
  <joint drake:acceleration="8.57" name="iiwa_joint7" type="revolute"><parent link="iiwa_link6"/><child link="iiwa_link7"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -0.9650419527584547 2.579809650210608"/><axis xyz="0 0 1"/><limit lower="-3.0543261909900767" upper="3.0543261909900767" effort="87" velocity="2.175"/></joint>
  <link name="iiwa_link7"><visual><geometry><mesh filename="package://iiwa/meshes/link7.dae"/></geometry></visual></link>
  <joint name="iiwa_flange_joint" type="fixed"><parent link="iiwa_link7"/><child link="iiwa_flange"/><origin xyz="0.0 0.0 0.1259999999999999" rpy="0.0 0.0 -0.9650419527584546"/></joint>
  <link name="iiwa_flange"/>
  <joint name="iiwa_joint_ee_kuka" type="fixed"><parent link="iiwa_flange"/><child link="iiwa_link_ee_kuka"/><origin xyz="0 0 0.045" rpy="0 0 0"/></joint>
  <link name="iiwa_link_ee_kuka"/>
  <joint name="iiwa_tool0_joint" type="fixed"><parent link="iiwa_flange"/><child link="iiwa_link_ee"/><origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/></joint>
  <link name="iiwa_link_ee"/>
  <frame name="iiwa_frame_ee" link="iiwa_link_ee" xyz="0 0 0" rpy="0 0 0"/>
</robot>
