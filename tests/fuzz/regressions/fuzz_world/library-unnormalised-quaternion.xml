<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<!-- Thesis 7.1, emptying a library: 12 shelves around a table; 11 cubes on the shelves
     (two on shelf-11 and two on shelf-8 as the thesis lists); goal: every cube on table-2.
     Boards at 0.45, 0.80 and 1.15 m are within the TIAGo's reach; aisles are >= 1.6 m. -->
<world version="1" name="library">
  <robot x="0" y="-1.2" yaw="1.5708"/>
  <planner seed="7" optimal="false" time_budget="600" top_grasp="true" side_grasp="true" max_iterations="60"/>
  <table name="table-2">
    <size width="1" depth="0.7" height="0.72"/>
    <position x="0" y="0" z="0"/>
  </table>
  <shelf name="shelf-0">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="-1.8" y="2.2" z="0"/>
  </shelf>
  <shelf name="shelf-1">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="-0.6" y="2.2" z="0"/>
  </shelf>
  <shelf name="shelf-2">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="0.6" y="2.2" z="0"/>
  </shelf>
  <shelf name="shelf-3">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="1.8" y="2.2" z="0"/>
  </shelf>
  <shelf name="shelf-4">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="2" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="1.8" y="-2.2" z="0"/>
    <orientation yaw="3.1415927"/>
  </shelf>
  <shelf name="shelf-5">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="0.6" y="-2.2" z="0"/>
    <orientation yaw="3.1415927"/>
  </shelf>
  <shelf name="shelf-6">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="-0.6" y="-2.2" z="0"/>
    <orientation yaw="3.1415927"/>
  </shelf>
  <shelf name="shelf-7">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="-0.8" y="-2.2" z="0"/>
    <orientation yaw="3.1415927"/>
  </shelf>
  <shelf name="shelf-8">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="3" y="0.6" z="0"/>
    <orientation yaw="-1.5707963"/>
  </shelf>
  <shelf name="shelf-9">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="3" y="-0.6" z="0"/>
    <orientation yaw="-1.5707963"/>
  </shelf>
  <shelf name="shelf-10">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="-3" y="-0.6" z="0"/>
    <orientation yaw="1.5707963"/>
  </shelf>
  <shelf name="shelf-11">
    <size width="0.8" depth="0.35" height="1.4"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02"/>
    <position x="-3" y="0.6" z="0"/>
    <orientation yaw="1.5707963"/>
  </shelf>
  <object>
    <name name="cube10"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="-0.15" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-11" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube1"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.15" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-11" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube2"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-3" surface="board-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube3"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="-0.1" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-4" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube4"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.1" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-5" surface="board-3"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube5"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-6" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube6"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.2" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-7" surface="board-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube7"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="-0.2" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-8" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube8"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.2" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-8" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube9"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.6" w="1.0"/>
    <reference ref="shelf-9" surface="board-3"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.05" y="-0.06" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="shelf-1" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <goal>(attached_to cube10 table-2)</goal>
  <goal>(attached_to cube1 table-2)</goal>
  <goal>(attached_to cube2 table-2)</goal>
  <goal>(attached_to cube3 table-2)</goal>
  <goal>(attached_to cube4 table-2)</goal>
  <goal>(attached_to cube5 table-2)</goal>
  <goal>(attached_to cube6 table-2)</goal>
  <goal>(attached_to cube7 table-2)</goal>
  <goal>(attached_to cube8 table-2)</goal>
  <goal>(attached_to cube9 table-2)</goal>
  <goal>(attached_to cube table-2)</goal>
</world>
