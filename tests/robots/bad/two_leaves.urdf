<!-- Well-formed, but with two leaf links: the effector link must be named. -->
<robot name="fork">
  <link name="base"/><link name="left"/><link name="right"/>
  <joint name="jl" type="revolute"><parent link="base"/><child link="left"/>
    <origin xyz="0 0.1 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="jr" type="continuous"><parent link="base"/><child link="right"/>
    <origin xyz="0 -0.1 0"/><axis xyz="0 0 1"/></joint>
</robot>
