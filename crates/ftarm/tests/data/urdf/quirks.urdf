<?xml version="1.0"?>
<!-- ftarm test file: limits absent or 0/0 (unlimited), '/' in names, an axis 0 -1 0, a non-unit
     axis, fixed joints before the first and after the last turning joint, a side branch. -->
<robot name="quirks/arm">
  <link name="world"/>
  <link name="arm/base"/>
  <link name="arm/l1"/><link name="arm/l2"/><link name="arm/l3"/><link name="arm/l4"/>
  <link name="arm/tool"/><link name="arm/tcp"/><link name="arm/sensor"/>
  <joint name="arm/mount" type="fixed"><parent link="world"/><child link="arm/base"/><origin xyz="0.1 0.2 0.3" rpy="0.1 -0.2 0.3"/></joint>
  <joint name="arm/j1" type="revolute"><parent link="arm/base"/><child link="arm/l1"/><origin xyz="0 0 0.2"/><axis xyz="0 0 2"/></joint>
  <joint name="arm/j2" type="revolute"><parent link="arm/l1"/><child link="arm/l2"/><origin xyz="0 0.05 0.1" rpy="0 0 0.3"/><axis xyz="0 -1 0"/><limit lower="0" upper="0" effort="1" velocity="1"/></joint>
  <joint name="arm/j3" type="continuous"><parent link="arm/l2"/><child link="arm/l3"/><origin xyz="0.3 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="1 1 0"/></joint>
  <joint name="arm/j4" type="revolute"><parent link="arm/l3"/><child link="arm/l4"/><origin xyz="0 0.25 0.02"/><axis xyz="0 0 -1"/><limit lower="-2" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="arm/sensor_joint" type="fixed"><parent link="arm/l2"/><child link="arm/sensor"/><origin xyz="0 0.1 0"/></joint>
  <joint name="arm/tool_joint" type="fixed"><parent link="arm/l4"/><child link="arm/tool"/><origin xyz="0.02 0 0.1" rpy="0 0.5 0"/></joint>
  <joint name="arm/tcp_joint" type="fixed"><parent link="arm/tool"/><child link="arm/tcp"/><origin xyz="0 0 0.05" rpy="0.2 0 0"/></joint>
</robot>
