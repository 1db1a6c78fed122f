<?xml version="1.0"?>
<!-- A link name holding a newline (&#10;): errors that list the links must stay on one line. -->
<robot name="newline">
  <link name="base&#10;link"/>
  <link name="tip"/>
  <link name="other"/>
  <joint name="j1" type="revolute">
    <parent link="base&#10;link"/><child link="tip"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
