<?xml version="1.0"?>
<robot name="hostile" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <xacro:macro name="double" params="text">
    <xacro:double text="${text + text}"/>
  </xacro:macro>
  <xacro:double text="laughs"/>
</robot>
