<?xml version="1.0"?>
<!-- J108 no-links, passing sample: the same robot without the defect.
     expect: no J108 -->
<robot name="rule_sample">
  <link name="base_link"/>
</robot>
