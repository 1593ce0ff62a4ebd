<?xml version="1.0"?>
<robot name="hostile" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <link name="leak_$(env JACOB_TEST_SECRET)"/>
</robot>
