<?xml version="1.0"?>
<robot name="fixedonly">
<link name="a"/><link name="b"/>
<joint name="weld" type="fixed"><parent link="a"/><child link="b"/></joint>
</robot>
