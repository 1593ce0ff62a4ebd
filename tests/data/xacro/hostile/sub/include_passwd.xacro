<?xml version="1.0"?>
<robot name="hostile" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <xacro:include filename="/etc/passwd"/>
</robot>
