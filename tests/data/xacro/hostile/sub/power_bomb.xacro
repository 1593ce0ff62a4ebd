<?xml version="1.0"?>
<robot name="hostile" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <link name="big_${9**9**9}"/>
</robot>
