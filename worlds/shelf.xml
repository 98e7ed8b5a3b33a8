<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<!-- Objects inside a bookcase, to be moved to a table. -->
<world version="1" name="shelf">
  <robot x="0" y="0" yaw="0"/>
  <planner seed="3" optimal="false" time_budget="600" top_grasp="true" side_grasp="true" max_iterations="60"/>
  <shelf name="bookcase-1">
    <size width="1" depth="0.4" height="1.45"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="0" y="1.3" z="0"/>
  </shelf>
  <table name="table-1">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="1.3" y="0" z="0"/>
    <orientation yaw="1.5707963"/>
  </table>
  <object>
    <name name="cube1"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="-0.25" y="-0.08" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="bookcase-1" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube2"/>
    <color r="0.2" g="0.4" b="1"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.2" y="-0.08" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="bookcase-1" surface="board-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cylinder1"/>
    <color r="1" g="0.85" b="0.2"/>
    <size radius="0.03" height="0.12"/>
    <position x="0" y="-0.08" z="0.06"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="bookcase-1" surface="board-2"/>
    <shape shape="cylinder"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube3"/>
    <color r="0.2" g="0.8" b="0.3"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.1" y="-0.08" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="bookcase-1" surface="board-3"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <goal>(attached_to cube1 table-1)</goal>
  <goal>(attached_to cube2 table-1)</goal>
  <goal>(attached_to cylinder1 table-1)</goal>
  <goal>(attached_to cube3 table-1)</goal>
</world>
