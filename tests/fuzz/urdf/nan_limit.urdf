<?xml version="1.0"?>
<!-- A limit that is not a number. -->
<robot name="nan_limit">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j1" type="prismatic">
    <parent link="base"/><child link="tip"/>
    <axis xyz="1 0 0"/>
    <limit lower="nan" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
