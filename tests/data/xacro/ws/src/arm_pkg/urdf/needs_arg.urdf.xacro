<?xml version="1.0"?>
<robot name="needs_arg" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="$(arg base_name)"/>
</robot>
