<?xml version="1.0"?>
<!-- J004 not-a-robot, passing sample: the same robot without the defect.
     expect: no J004 -->
<robot name="rule_sample" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="segment" params="name">
    <link name="${name}"/>
  </xacro:macro>
  <xacro:segment name="base_link"/>
</robot>
