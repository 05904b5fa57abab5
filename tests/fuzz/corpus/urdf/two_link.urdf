<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision></link>
  <link name="tool0"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="10" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="upper"/><child link="tool0"/><origin xyz="0 0 0.4" rpy="0 1.57 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="10" velocity="1"/></joint>
</robot>
