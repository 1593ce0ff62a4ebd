<?xml version="1.0"?>
<!-- Makes sample_urdfs/rules the package jacob_rule_samples (for $(find) and package:// samples). -->
<package format="3">
  <name>jacob_rule_samples</name>
  <version>0.0.0</version>
  <description>Rule samples for jacob check.</description>
  <maintainer email="jacob@example.com">jacob</maintainer>
  <license>MIT</license>
</package>
