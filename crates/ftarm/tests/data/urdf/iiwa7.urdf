<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (iiwa7.urdf); not a vendor file -->
<robot name="iiwa7">
  <link name="lbr_link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint name="lbr_joint1" type="revolute"><parent link="lbr_link0"/><child link="lbr_link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="87" velocity="2.175"/></joint>
  <link name="lbr_link1"><visual><geometry><mesh filename="package://lbr/meshes/link1.dae"/></geometry></visual></link>
  <joint name="lbr_joint2" type="revolute"><parent link="lbr_link1"/><child link="lbr_link2"/><origin xyz="0.0 0.0 0.34" rpy="0.0 0.0 0.0"/><axis xyz="0 1 0"/><limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="87" velocity="2.175"/></joint>
  <link name="lbr_link2"><visual><geometry><mesh filename="package://lbr/meshes/link2.dae"/></geometry></visual></link>
  <joint name="lbr_joint3" type="revolute"><parent link="lbr_link2"/><child link="lbr_link3"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="87" velocity="2.175"/></joint>
  <link name="lbr_link3"><visual><geometry><mesh filename="package://lbr/meshes/link3.dae"/></geometry></visual></link>
  <joint name="lbr_joint4" type="revolute"><parent link="lbr_link3"/><child link="lbr_link4"/><origin xyz="0.0 0.0 0.39999999999999997" rpy="0.0 0.0 0.0"/><axis xyz="0 -1 0"/><limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="87" velocity="2.175"/></joint>
  <link name="lbr_link4"><visual><geometry><mesh filename="package://lbr/meshes/link4.dae"/></geometry></visual></link>
  <joint name="lbr_joint5" type="revolute"><parent link="lbr_link4"/><child link="lbr_link5"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="87" velocity="2.175"/></joint>
  <link name="lbr_link5"><visual><geometry><mesh filename="package://lbr/meshes/link5.dae"/></geometry></visual></link>
  <joint name="lbr_joint6" type="revolute"><parent link="lbr_link5"/><child link="lbr_link6"/><origin xyz="0.0 0.0 0.40000000000000013" rpy="0.0 0.0 0.0"/><axis xyz="0 1 0"/><limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="87" velocity="2.175"/></joint>
  <link name="lbr_link6"><visual><geometry><mesh filename="package://lbr/meshes/link6.dae"/></geometry></visual></link>
  <joint name="lbr_joint7" type="revolute"><parent link="lbr_link6"/><child link="lbr_link7"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.0543261909900767" upper="3.0543261909900767" effort="87" velocity="2.175"/></joint>
  <link name="lbr_link7"><visual><geometry><mesh filename="package://lbr/meshes/link7.dae"/></geometry></visual></link>
  <joint name="lbr_flange_joint" type="fixed"><parent link="lbr_link7"/><child link="lbr_flange"/><origin xyz="0.0 0.0 0.1259999999999999" rpy="0.0 0.0 0.0"/></joint>
  <link name="lbr_flange"/>
</robot>
