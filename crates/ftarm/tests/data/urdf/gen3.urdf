<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (gen3.urdf); not a vendor file -->
<robot name="GEN3_URDF_V12" version="1.0">
  <link name="link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint name="joint1" type="continuous"><parent link="link0"/><child link="link1"/><origin xyz="0.0 0.0 0.0" rpy="3.1416 0.0 0.5007"/><axis xyz="0 0 1"/><limit effort="39" velocity="1.39"/></joint>
  <link name="link1"><visual><geometry><mesh filename="package://arm/meshes/link1.dae"/></geometry></visual></link>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.0 0.0 -0.2848" rpy="1.1199 0.0 -1.0701"/><axis xyz="1 0 0"/><limit lower="-2.2399991952408222" upper="2.2399991952408222" effort="87" velocity="2.175"/></joint>
  <link name="link2"><visual><geometry><mesh filename="package://arm/meshes/link2.dae"/></geometry></visual></link>
  <joint name="joint3" type="continuous"><parent link="link2"/><child link="link3"/><origin xyz="-0.0118 0.0 0.0" rpy="1.1108 0.1925 3.0471"/><axis xyz="0 0 1"/><limit effort="39" velocity="1.39"/></joint>
  <link name="link3"><visual><geometry><mesh filename="package://arm/meshes/link3.dae"/></geometry></visual></link>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0.0 0.0 -0.4208" rpy="-0.9637 0.0 -2.9274"/><axis xyz="1 0 0"/><limit lower="-2.5700008142201543" upper="2.5700008142201543" effort="87" velocity="2.175"/></joint>
  <link name="link4"><visual><geometry><mesh filename="package://arm/meshes/link4.dae"/></geometry></visual></link>
  <joint name="joint5" type="continuous"><parent link="link4"/><child link="link5"/><origin xyz="-0.0128 0.0 0.0" rpy="-0.9636 -0.0176 3.1294"/><axis xyz="0 0 1"/><limit effort="39" velocity="1.39"/></joint>
  <link name="link5"><visual><geometry><mesh filename="package://arm/meshes/link5.dae"/></geometry></visual></link>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0.0 0.0 -0.3143" rpy="1.7679 0.0 -3.1202"/><axis xyz="1 0 0"/><limit lower="-2.0900003633366735" upper="2.0900003633366735" effort="87" velocity="2.175"/></joint>
  <link name="link6"><visual><geometry><mesh filename="package://arm/meshes/link6.dae"/></geometry></visual></link>
  <joint name="joint7" type="continuous"><parent link="link6"/><child link="link7"/><origin xyz="0.0 0.0 0.0" rpy="1.8244 0.6751 -2.981"/><axis xyz="0 0 1"/><limit effort="39" velocity="1.39"/></joint>
  <link name="link7"><visual><geometry><mesh filename="package://arm/meshes/link7.dae"/></geometry></visual></link>
  <joint name="flange_joint" type="fixed"><parent link="link7"/><child link="flange"/><origin xyz="0.0 0.0 -0.1674" rpy="3.1416 0.0 -0.8798"/></joint>
  <link name="flange"/>
</robot>
