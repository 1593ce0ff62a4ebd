<?xml version="1.0"?>
<robot name="hostile" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <xacro:property name="payload" value="exec(arg('code'))"/>
  <link name="leak_$(eval ${payload})"/>
</robot>
