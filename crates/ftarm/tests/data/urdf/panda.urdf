<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (panda.urdf); not a vendor file -->
<robot name="panda">
  <link name="panda_link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint name="panda_joint1" type="revolute"><parent link="panda_link0"/><child link="panda_link1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.897300663517399" upper="2.897300663517399" effort="87" velocity="2.175"/></joint>
  <link name="panda_link1"><visual><geometry><mesh filename="package://panda/meshes/link1.dae"/></geometry></visual></link>
  <joint name="panda_joint2" type="revolute"><parent link="panda_link1"/><child link="panda_link2"/><origin xyz="0.0 0.0 0.333" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-1.762799997806793" upper="1.762799997806793" effort="87" velocity="2.175"/></joint>
  <link name="panda_link2"><visual><geometry><mesh filename="package://panda/meshes/link2.dae"/></geometry></visual></link>
  <joint name="panda_joint3" type="revolute"><parent link="panda_link2"/><child link="panda_link3"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.897300663517399" upper="2.897300663517399" effort="87" velocity="2.175"/></joint>
  <link name="panda_link3"><visual><geometry><mesh filename="package://panda/meshes/link3.dae"/></geometry></visual></link>
  <joint name="panda_joint4" type="revolute"><parent link="panda_link3"/><child link="panda_link4"/><origin xyz="0.0825 0.0 0.316" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-3.071800427461044" upper="-0.06979920744575722" effort="87" velocity="2.175"/></joint>
  <link name="panda_link4"><visual><geometry><mesh filename="package://panda/meshes/link4.dae"/></geometry></visual></link>
  <joint name="panda_joint5" type="revolute"><parent link="panda_link4"/><child link="panda_link5"/><origin xyz="-0.0825 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.897300663517399" upper="2.897300663517399" effort="87" velocity="2.175"/></joint>
  <link name="panda_link5"><visual><geometry><mesh filename="package://panda/meshes/link5.dae"/></geometry></visual></link>
  <joint name="panda_joint6" type="revolute"><parent link="panda_link5"/><child link="panda_link6"/><origin xyz="0.0 0.0 0.3839999999999999" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-0.01750041640974714" upper="3.7524997796898565" effort="87" velocity="2.175"/></joint>
  <link name="panda_link6"><visual><geometry><mesh filename="package://panda/meshes/link6.dae"/></geometry></visual></link>
  <joint name="panda_joint7" type="revolute"><parent link="panda_link6"/><child link="panda_link7"/><origin xyz="0.088 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="-2.897300663517399" upper="2.897300663517399" effort="87" velocity="2.175"/></joint>
  <link name="panda_link7"><visual><geometry><mesh filename="package://panda/meshes/link7.dae"/></geometry></visual></link>
  <joint name="panda_flange_joint" type="fixed"><parent link="panda_link7"/><child link="panda_flange"/><origin xyz="0.0 0.0 0.10699999999999998" rpy="0.0 0.0 0.0"/></joint>
  <link name="panda_flange"/>
</robot>
