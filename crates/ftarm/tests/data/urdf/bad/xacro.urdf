<?xml version="1.0"?>
<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="d1" value="0.333"/>
<xacro:macro name="arm" params="prefix"><link name="${prefix}l0"/></xacro:macro>
<xacro:arm prefix="a_"/>
</robot>
