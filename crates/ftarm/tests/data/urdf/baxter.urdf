<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (baxter.urdf); not a vendor file -->
<robot name="baxter">
  <link name="torso"/>
  <joint name="left_torso_arm_mount" type="fixed"><parent link="torso"/><child link="left_link0"/><origin xyz="0.024645 0.219645 0.118588" rpy="0.0 0.0 0.7854"/></joint>
  <link name="left_link0"/>
  <joint name="left_joint1" type="revolute"><parent link="left_link0"/><child link="left_link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-1.7016803127312032" upper="1.7016803127312032" effort="87" velocity="2.175"/></joint>
  <link name="left_link1"><visual><geometry><mesh filename="package://left/meshes/link1.dae"/></geometry></visual></link>
  <joint name="left_joint2" type="revolute"><parent link="left_link1"/><child link="left_link2"/><origin xyz="0.069 0.0 0.27035" rpy="0.0 1.5707963267948966 1.5707963267948966"/><axis xyz="0 0 1"/><limit lower="-2.1469993260483045" upper="1.0470003289911225" effort="87" velocity="2.175"/></joint>
  <link name="left_link2"><visual><geometry><mesh filename="package://left/meshes/link2.dae"/></geometry></visual></link>
  <joint name="left_joint3" type="revolute"><parent link="left_link2"/><child link="left_link3"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.054179583332909" upper="3.054179583332909" effort="87" velocity="2.175"/></joint>
  <link name="left_link3"><visual><geometry><mesh filename="package://left/meshes/link3.dae"/></geometry></visual></link>
  <joint name="left_joint4" type="revolute"><parent link="left_link3"/><child link="left_link4"/><origin xyz="0.069 0.0 0.36442" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-0.05000019241113355" upper="2.6180008593085025" effort="87" velocity="2.175"/></joint>
  <link name="left_link4"><visual><geometry><mesh filename="package://left/meshes/link4.dae"/></geometry></visual></link>
  <joint name="left_joint5" type="revolute"><parent link="left_link4"/><child link="left_link5"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.0590001827269173" upper="3.0590001827269173" effort="87" velocity="2.175"/></joint>
  <link name="left_link5"><visual><geometry><mesh filename="package://left/meshes/link5.dae"/></geometry></visual></link>
  <joint name="left_joint6" type="revolute"><parent link="left_link5"/><child link="left_link6"/><origin xyz="0.010000000000000009 0.0 0.37429" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-1.5707963267948966" upper="2.094000657982245" effort="87" velocity="2.175"/></joint>
  <link name="left_link6"><visual><geometry><mesh filename="package://left/meshes/link6.dae"/></geometry></visual></link>
  <joint name="left_joint7" type="revolute"><parent link="left_link6"/><child link="left_link7"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.0590001827269173" upper="3.0590001827269173" effort="87" velocity="2.175"/></joint>
  <link name="left_link7"><visual><geometry><mesh filename="package://left/meshes/link7.dae"/></geometry></visual></link>
  <joint name="left_flange_joint" type="fixed"><parent link="left_link7"/><child link="left_flange"/><origin xyz="0.0 0.0 0.2295250000000001" rpy="0.0 0.0 0.0"/></joint>
  <link name="left_flange"/>
  <joint name="right_torso_arm_mount" type="fixed"><parent link="torso"/><child link="right_link0"/><origin xyz="0.024645 -0.219645 0.118588" rpy="0.0 0.0 -0.7854"/></joint>
  <link name="right_link0"/>
  <joint name="right_joint1" type="revolute"><parent link="right_link0"/><child link="right_link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-1.7016803127312032" upper="1.7016803127312032" effort="87" velocity="2.175"/></joint>
  <link name="right_link1"><visual><geometry><mesh filename="package://right/meshes/link1.dae"/></geometry></visual></link>
  <joint name="right_joint2" type="revolute"><parent link="right_link1"/><child link="right_link2"/><origin xyz="0.069 0.0 0.27035" rpy="0.0 1.5707963267948966 1.5707963267948966"/><axis xyz="0 0 1"/><limit lower="-2.1469993260483045" upper="1.0470003289911225" effort="87" velocity="2.175"/></joint>
  <link name="right_link2"><visual><geometry><mesh filename="package://right/meshes/link2.dae"/></geometry></visual></link>
  <joint name="right_joint3" type="revolute"><parent link="right_link2"/><child link="right_link3"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.054179583332909" upper="3.054179583332909" effort="87" velocity="2.175"/></joint>
  <link name="right_link3"><visual><geometry><mesh filename="package://right/meshes/link3.dae"/></geometry></visual></link>
  <joint name="right_joint4" type="revolute"><parent link="right_link3"/><child link="right_link4"/><origin xyz="0.069 0.0 0.36442" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-0.05000019241113355" upper="2.6180008593085025" effort="87" velocity="2.175"/></joint>
  <link name="right_link4"><visual><geometry><mesh filename="package://right/meshes/link4.dae"/></geometry></visual></link>
  <joint name="right_joint5" type="revolute"><parent link="right_link4"/><child link="right_link5"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.0590001827269173" upper="3.0590001827269173" effort="87" velocity="2.175"/></joint>
  <link name="right_link5"><visual><geometry><mesh filename="package://right/meshes/link5.dae"/></geometry></visual></link>
  <joint name="right_joint6" type="revolute"><parent link="right_link5"/><child link="right_link6"/><origin xyz="0.010000000000000009 0.0 0.37429" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-1.5707963267948966" upper="2.094000657982245" effort="87" velocity="2.175"/></joint>
  <link name="right_link6"><visual><geometry><mesh filename="package://right/meshes/link6.dae"/></geometry></visual></link>
  <joint name="right_joint7" type="revolute"><parent link="right_link6"/><child link="right_link7"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.0590001827269173" upper="3.0590001827269173" effort="87" velocity="2.175"/></joint>
  <link name="right_link7"><visual><geometry><mesh filename="package://right/meshes/link7.dae"/></geometry></visual></link>
  <joint name="right_flange_joint" type="fixed"><parent link="right_link7"/><child link="right_flange"/><origin xyz="0.0 0.0 0.2295250000000001" rpy="0.0 0.0 0.0"/></joint>
  <link name="right_flange"/>
</robot>
