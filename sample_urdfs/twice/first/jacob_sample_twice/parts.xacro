<?xml version="1.0"?>
<!-- Included by the J128 package-found-twice samples. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"/>
