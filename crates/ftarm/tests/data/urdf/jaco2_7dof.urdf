<?xml version="1.0"?>
<!-- ftarm test file written by make_test_urdfs.py from assets/robots (jaco2_7dof.urdf); not a vendor file -->
<robot name="j2s7s300">
  <link name="j2s7s300_link0"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>
  <joint name="j2s7s300_joint1" type="continuous"><parent link="j2s7s300_link0"/><child link="j2s7s300_link1"/><origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 3.141592653589793"/><axis xyz="0 0 1"/></joint>
  <link name="j2s7s300_link1"><visual><geometry><mesh filename="package://j2s7s300/meshes/link1.dae"/></geometry></visual></link>
  <joint name="j2s7s300_joint2" type="revolute"><parent link="j2s7s300_link1"/><child link="j2s7s300_link2"/><origin xyz="0.0 0.0 -0.2755" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="0.8203047484373349" upper="5.462880558742252" effort="87" velocity="2.175"/></joint>
  <link name="j2s7s300_link2"><visual><geometry><mesh filename="package://j2s7s300/meshes/link2.dae"/></geometry></visual></link>
  <joint name="j2s7s300_joint3" type="continuous"><parent link="j2s7s300_link2"/><child link="j2s7s300_link3"/><origin xyz="0.0 0.0 -0.0016" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/></joint>
  <link name="j2s7s300_link3"><visual><geometry><mesh filename="package://j2s7s300/meshes/link3.dae"/></geometry></visual></link>
  <joint name="j2s7s300_joint4" type="revolute"><parent link="j2s7s300_link3"/><child link="j2s7s300_link4"/><origin xyz="0.0 0.0 -0.41" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="0.5235987755982988" upper="5.759586531581287" effort="87" velocity="2.175"/></joint>
  <link name="j2s7s300_link4"><visual><geometry><mesh filename="package://j2s7s300/meshes/link4.dae"/></geometry></visual></link>
  <joint name="j2s7s300_joint5" type="continuous"><parent link="j2s7s300_link4"/><child link="j2s7s300_link5"/><origin xyz="0.0 0.0 -0.011399999999999999" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/></joint>
  <link name="j2s7s300_link5"><visual><geometry><mesh filename="package://j2s7s300/meshes/link5.dae"/></geometry></visual></link>
  <joint name="j2s7s300_joint6" type="revolute"><parent link="j2s7s300_link5"/><child link="j2s7s300_link6"/><origin xyz="0.0 0.0 -0.31105" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/><limit lower="1.1344640137963142" upper="5.1487212933832724" effort="87" velocity="2.175"/></joint>
  <link name="j2s7s300_link6"><visual><geometry><mesh filename="package://j2s7s300/meshes/link6.dae"/></geometry></visual></link>
  <joint name="j2s7s300_joint7" type="continuous"><parent link="j2s7s300_link6"/><child link="j2s7s300_link7"/><origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/><axis xyz="0 0 1"/></joint>
  <link name="j2s7s300_link7"><visual><geometry><mesh filename="package://j2s7s300/meshes/link7.dae"/></geometry></visual></link>
  <joint name="j2s7s300_flange_joint" type="fixed"><parent link="j2s7s300_link7"/><child link="j2s7s300_flange"/><origin xyz="0.0 0.0 -0.26375" rpy="0.0 0.0 0.0"/></joint>
  <link name="j2s7s300_flange"/>
  <joint name="j2s7s300_joint_finger_1" type="revolute"><parent link="j2s7s300_link7"/><child link="j2s7s300_link_finger_1"/><origin xyz="0.003 0.03 -0.11" rpy="-1.57 0.43 -1.67"/><axis xyz="0 0 1"/><limit lower="0" upper="1.51" effort="2" velocity="1"/></joint>
  <link name="j2s7s300_link_finger_1"/>
  <joint name="j2s7s300_joint_finger_tip_1" type="revolute"><parent link="j2s7s300_link_finger_1"/><child link="j2s7s300_link_finger_tip_1"/><origin xyz="0.044 -0.003 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="2" effort="2" velocity="1"/></joint>
  <link name="j2s7s300_link_finger_tip_1"/>
  <joint name="j2s7s300_joint_finger_2" type="revolute"><parent link="j2s7s300_link7"/><child link="j2s7s300_link_finger_2"/><origin xyz="0.003 0.03 -0.11" rpy="-1.57 0.43 -1.67"/><axis xyz="0 0 1"/><limit lower="0" upper="1.51" effort="2" velocity="1"/></joint>
  <link name="j2s7s300_link_finger_2"/>
  <joint name="j2s7s300_joint_finger_tip_2" type="revolute"><parent link="j2s7s300_link_finger_2"/><child link="j2s7s300_link_finger_tip_2"/><origin xyz="0.044 -0.003 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="2" effort="2" velocity="1"/></joint>
  <link name="j2s7s300_link_finger_tip_2"/>
  <joint name="j2s7s300_joint_finger_3" type="revolute"><parent link="j2s7s300_link7"/><child link="j2s7s300_link_finger_3"/><origin xyz="0.003 0.03 -0.11" rpy="-1.57 0.43 -1.67"/><axis xyz="0 0 1"/><limit lower="0" upper="1.51" effort="2" velocity="1"/></joint>
  <link name="j2s7s300_link_finger_3"/>
  <joint name="j2s7s300_joint_finger_tip_3" type="revolute"><parent link="j2s7s300_link_finger_3"/><child link="j2s7s300_link_finger_tip_3"/><origin xyz="0.044 -0.003 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="2" effort="2" velocity="1"/></joint>
  <link name="j2s7s300_link_finger_tip_3"/>
</robot>
