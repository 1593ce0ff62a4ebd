<?xml version="1.0"?>
<robot name="hostile" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <xacro:include filename="include_self.xacro"/>
</robot>
