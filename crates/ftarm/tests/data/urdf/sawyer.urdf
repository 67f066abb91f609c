<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (sawyer.urdf); not a vendor file -->
<robot name="sawyer">
  <link name="right_link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint name="right_joint1" type="revolute"><parent link="right_link0"/><child link="right_link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 -2.4161011999888324"/><axis xyz="0 0 1"/><limit lower="-3.0502997164057257" upper="3.0502997164057257" effort="87" velocity="2.175"/></joint>
  <link name="right_link1"><visual><geometry><mesh filename="package://right/meshes/link1.dae"/></geometry></visual></link>
  <joint name="right_joint2" type="revolute"><parent link="right_link1"/><child link="right_link2"/><origin xyz="-0.06060204793422985 0.05374376043949016 0.317" rpy="-1.5707963267948966 0.2789997784886824 2.4161011999888324"/><axis xyz="0 0 1"/><limit lower="-3.8095004877307392" upper="2.2736002740002172" effort="87" velocity="2.175"/></joint>
  <link name="right_link2"><visual><geometry><mesh filename="package://right/meshes/link2.dae"/></geometry></visual></link>
  <joint name="right_joint3" type="revolute"><parent link="right_link2"/><child link="right_link3"/><origin xyz="0.0 0.0 0.1925" rpy="-1.5707963267948966 0.6389378583091219 -1.849796105283579"/><axis xyz="0 0 1"/><limit lower="-3.042599323745927" upper="3.042599323745927" effort="87" velocity="2.175"/></joint>
  <link name="right_link3"><visual><geometry><mesh filename="package://right/meshes/link3.dae"/></geometry></visual></link>
  <joint name="right_joint4" type="revolute"><parent link="right_link3"/><child link="right_link4"/><origin xyz="0.0 0.0 0.4" rpy="1.5707963267948966 0.617347082106334 -0.638937858309122"/><axis xyz="0 0 1"/><limit lower="-3.043899594038663" upper="3.043899594038663" effort="87" velocity="2.175"/></joint>
  <link name="right_link4"><visual><geometry><mesh filename="package://right/meshes/link4.dae"/></geometry></visual></link>
  <joint name="right_joint5" type="revolute"><parent link="right_link4"/><child link="right_link5"/><origin xyz="0.0 0.0 -0.1685" rpy="-1.5707963267948966 0.8420126606473194 0.6173470821063339"/><axis xyz="0 0 1"/><limit lower="-2.976100533915691" upper="2.976100533915691" effort="87" velocity="2.175"/></joint>
  <link name="right_link5"><visual><geometry><mesh filename="package://right/meshes/link5.dae"/></geometry></visual></link>
  <joint name="right_joint6" type="revolute"><parent link="right_link5"/><child link="right_link6"/><origin xyz="0.0 0.0 0.4" rpy="-1.5707963267948966 0.23330060072086783 2.2995799929424736"/><axis xyz="0 0 1"/><limit lower="-2.976100533915691" upper="2.976100533915691" effort="87" velocity="2.175"/></joint>
  <link name="right_link6"><visual><geometry><mesh filename="package://right/meshes/link6.dae"/></geometry></visual></link>
  <joint name="right_joint7" type="revolute"><parent link="right_link6"/><child link="right_link7"/><origin xyz="0.0 0.0 0.1363" rpy="-1.5707963267948966 -0.26423292328569625 2.908292052868925"/><axis xyz="0 0 1"/><limit lower="-4.712399452360202" upper="4.712399452360202" effort="87" velocity="2.175"/></joint>
  <link name="right_link7"><visual><geometry><mesh filename="package://right/meshes/link7.dae"/></geometry></visual></link>
  <joint name="right_flange_joint" type="fixed"><parent link="right_link7"/><child link="right_flange"/><origin xyz="0.0 0.0 0.13449999999999995" rpy="0.0 0.0 0.26423292328569614"/></joint>
  <link name="right_flange"/>
  <joint name="head_pan" type="revolute"><parent link="right_link1"/><child link="head"/><origin xyz="0 0 0.2965" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-5.09" upper="0.91" effort="8" velocity="1.8"/></joint>
  <link name="head"/>
  <joint name="right_arm_itb" type="fixed"><parent link="right_link2"/><child link="right_arm_itb"/><origin xyz="-0.055 0 0.2" rpy="0 -1.5708 0"/></joint>
  <link name="right_arm_itb"/>
</robot>
