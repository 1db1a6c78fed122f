<robot name="broken">
  <link name="a">
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/>
</robot>
