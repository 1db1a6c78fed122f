<?xml version="1.0"?>
<!-- A small 3-D arm for the tests: a base yaw about z, then three pitch joints about y with
     links of 0.3 and 0.25 m; the tests put the tool point 0.2 m along the hand link's x
     (effector_point). Four joints move a point in 3-D, so the position task (n = 3) is
     redundant by one. -->
<robot name="arm4">
  <link name="base"/>
  <link name="turret"/>
  <link name="upper"/>
  <link name="fore"/>
  <link name="hand"/>
  <joint name="yaw" type="revolute">
    <parent link="base"/><child link="turret"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="1" velocity="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0.2" upper="2.2" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="fore"/><child link="hand"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.5" effort="1" velocity="1"/>
  </joint>
</robot>
