<?xml version="1.0"?>
<!-- J004 not-a-robot, failing sample: a macro library: it expands to no link.
     expect: J004 error (no line) -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="segment" params="name">
    <link name="${name}"/>
  </xacro:macro>
</robot>
