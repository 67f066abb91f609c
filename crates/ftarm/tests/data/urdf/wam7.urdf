<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (wam7.urdf); not a vendor file -->
<robot name="wam7">
  <link name="wam/link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint name="wam/joint1" type="revolute"><parent link="wam/link0"/><child link="wam/link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.5999995334034325" upper="2.5999995334034325" effort="87" velocity="2.175"/></joint>
  <link name="wam/link1"><visual><geometry><mesh filename="package://wam/meshes/link1.dae"/></geometry></visual></link>
  <joint name="wam/joint2" type="revolute"><parent link="wam/link1"/><child link="wam/link2"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948968 0.0 0.0"/><axis xyz="0 0 -1"/><limit lower="-2.0000007151283343" upper="2.0000007151283343" effort="87" velocity="2.175"/></joint>
  <link name="wam/link2"><visual><geometry><mesh filename="package://wam/meshes/link2.dae"/></geometry></visual></link>
  <joint name="wam/joint3" type="revolute"><parent link="wam/link2"/><child link="wam/link3"/><origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948968 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.800000303047967" upper="2.800000303047967" effort="87" velocity="2.175"/></joint>
  <link name="wam/link3"><visual><geometry><mesh filename="package://wam/meshes/link3.dae"/></geometry></visual></link>
  <joint name="wam/joint4" type="revolute"><parent link="wam/link3"/><child link="wam/link4"/><origin xyz="0.045 0.0 0.55" rpy="1.5707963267948968 0.0 0.0"/><axis xyz="0 0 -1"/><limit lower="-0.8999999727419" upper="3.0999997121855163" effort="87" velocity="2.175"/></joint>
  <link name="wam/link4"><visual><geometry><mesh filename="package://wam/meshes/link4.dae"/></geometry></visual></link>
  <joint name="wam/joint5" type="revolute"><parent link="wam/link4"/><child link="wam/link5"/><origin xyz="-0.045 0.0 0.0" rpy="-1.5707963267948968 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-4.7599998170498425" upper="1.2400005830059073" effort="87" velocity="2.175"/></joint>
  <link name="wam/link5"><visual><geometry><mesh filename="package://wam/meshes/link5.dae"/></geometry></visual></link>
  <joint name="wam/joint6" type="revolute"><parent link="wam/link5"/><child link="wam/link6"/><origin xyz="0.0 0.0 0.30000000000000004" rpy="1.5707963267948968 0.0 0.0"/><axis xyz="0 0 -1"/><limit lower="-1.5999991758392655" upper="1.5999991758392655" effort="87" velocity="2.175"/></joint>
  <link name="wam/link6"><visual><geometry><mesh filename="package://wam/meshes/link6.dae"/></geometry></visual></link>
  <joint name="wam/joint7" type="revolute"><parent link="wam/link6"/><child link="wam/link7"/><origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948968 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.9999993273632493" upper="2.9999993273632493" effort="87" velocity="2.175"/></joint>
  <link name="wam/link7"><visual><geometry><mesh filename="package://wam/meshes/link7.dae"/></geometry></visual></link>
  <joint name="wam/flange_joint" type="fixed"><parent link="wam/link7"/><child link="wam/flange"/><origin xyz="0.0 0.0 0.06000000000000005" rpy="0.0 0.0 0.0"/></joint>
  <link name="wam/flange"/>
</robot>
