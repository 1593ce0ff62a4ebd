<?xml version="1.0"?>
<!-- One of two packages of the same name, for the J128 package-found-twice sample. -->
<package format="3">
  <name>jacob_sample_twice</name>
  <version>0.0.0</version>
  <description>Half of the J128 rule sample.</description>
  <maintainer email="jacob@example.com">jacob</maintainer>
  <license>MIT</license>
</package>
