<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<!-- tabletop.xml with a pinned goal: cube1 must end on table-2 exactly at (-0.2, 0.1) in the
     table top's frame (the end nearest the robot), turned by 0.5 rad. -->
<world version="1" name="tabletop-pinned">
  <robot x="0" y="0" yaw="0"/>
  <planner seed="1" optimal="false" time_budget="300" top_grasp="true" side_grasp="true" max_iterations="50"/>
  <table name="table-1">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="1" y="0" z="0"/>
  </table>
  <table name="table-2">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="0" y="1.5" z="0"/>
    <orientation yaw="1.5707963"/>
  </table>
  <object>
    <name name="cube1"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="-0.15" y="0.12" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cylinder1"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size radius="0.03" height="0.15"/>
    <position x="-0.2" y="-0.1" z="0.075"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="cylinder"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="sphere1"/>
    <color r="0.2" g="0.8" b="0.3"/>
    <size radius="0.03"/>
    <position x="0.05" y="0" z="0.03"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="sphere"/>
    <graspable graspable="true"/>
  </object>
  <goal surface="top" x="-0.2" y="0.1" yaw="0.5">(attached_to cube1 table-2)</goal>
</world>
