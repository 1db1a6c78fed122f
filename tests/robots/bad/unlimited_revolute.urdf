<!-- A revolute joint without <limit>: it loads, but cannot be learned in normalised units. -->
<robot name="unlimited">
  <link name="base"/><link name="arm"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/></joint>
</robot>
