<?xml version="1.0"?>
<!-- J108 no-links, failing sample: the robot declares no link.
     expect: J108 error -->
<robot name="rule_sample">  <!-- defect -->
</robot>
