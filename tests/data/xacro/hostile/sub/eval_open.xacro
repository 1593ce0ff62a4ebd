<?xml version="1.0"?>
<robot name="hostile" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <!-- xacro's lexer ends $(...) at the first ')', so the call is smuggled in a property. -->
  <xacro:property name="payload" value="open(arg('canary'), 'w').write('pwned')"/>
  <link name="leak_$(eval ${payload})"/>
</robot>
