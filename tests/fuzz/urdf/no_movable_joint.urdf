<?xml version="1.0"?>
<!-- Only fixed joints: nothing for the learner to command. -->
<robot name="rigid">
  <link name="base"/>
  <link name="tip"/>
  <joint name="weld" type="fixed">
    <parent link="base"/><child link="tip"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
</robot>
