<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<!-- A user's kitchen (issue 17, "reach every board"): a 3-board pantry shelf facing the
     robot, boards at 0.50, 0.85 and 1.20 m with 0.28 m clear above the top one, and a
     table. Goal: fetch the small box from the middle of the top board and the can from the
     middle board onto the table, and put the jar away in the pantry. -->
<world version="1" name="kitchen">
  <robot x="0" y="0" yaw="1.5708"/>
  <planner seed="1" optimal="false" time_budget="600" top_grasp="true" side_grasp="true" max_iterations="60"/>
  <shelf name="pantry">
    <size width="0.8" depth="0.4" height="1.5"/>
    <boards count="3" bottom="0.5" spacing="0.35" thickness="0.02"/>
    <position x="0" y="1.4" z="0"/>
  </shelf>
  <table name="table">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="1.4" y="0" z="0"/>
    <orientation yaw="1.5707963"/>
  </table>
  <object>
    <name name="box_small"/>
    <color r="0.95" g="0.55" b="0.15"/>
    <size x="0.05" y="0.05" z="0.08"/>
    <position x="0" y="0" z="0.04"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="pantry" surface="board-3"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="can"/>
    <color r="0.8" g="0.1" b="0.1"/>
    <size radius="0.033" height="0.12"/>
    <position x="0.2" y="0" z="0.06"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="pantry" surface="board-2"/>
    <shape shape="cylinder"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="rice"/>
    <color r="0.95" g="0.95" b="0.85"/>
    <size x="0.06" y="0.06" z="0.15"/>
    <position x="-0.2" y="0" z="0.075"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="pantry" surface="board-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="jar"/>
    <color r="0.3" g="0.6" b="0.9"/>
    <size radius="0.03" height="0.1"/>
    <position x="0" y="0.1" z="0.05"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table" surface="top"/>
    <shape shape="cylinder"/>
    <graspable graspable="true"/>
  </object>
  <goal>(attached_to box_small table)</goal>
  <goal>(attached_to can table)</goal>
  <goal>(attached_to jar pantry)</goal>
</world>
