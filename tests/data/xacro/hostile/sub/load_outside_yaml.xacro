<?xml version="1.0"?>
<robot name="hostile" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <xacro:property name="data" value="${xacro.load_yaml('../outside.yaml')}"/>
  <link name="${data.secret}"/>
</robot>
