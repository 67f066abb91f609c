<?xml version="1.0"?>
<robot name="cycle">
<link name="a"/><link name="b"/><link name="c"/><link name="root"/>
<joint name="r" type="revolute"><parent link="root"/><child link="a"/><axis xyz="0 0 1"/></joint>
<joint name="ab" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/></joint>
<joint name="bc" type="continuous"><parent link="c"/><child link="b"/><axis xyz="0 1 0"/></joint>
</robot>
