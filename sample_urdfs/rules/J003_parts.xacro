<?xml version="1.0"?>
<!-- Included by J003_package-not-found_pass.urdf.xacro through $(find jacob_rule_samples). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"/>
