<?xml version="1.0"?>
<world version="1" name="too_small">
  <robot x="0" y="0" yaw="0"/>
  <table name="table-1">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="1" y="0" z="0"/>
  </table>
  <table name="stool">
    <size width="0.2" depth="0.2" height="0.5"/>
    <position x="0" y="1.5" z="0"/>
  </table>
  <object>
    <name name="crate"/>
    <size x="0.3" y="0.3" z="0.1"/>
    <position x="0" y="0" z="0.05"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <goal>(attached_to crate stool)</goal>
</world>
