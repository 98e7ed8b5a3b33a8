<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<!-- Thesis 7.3, closing distances: the 7.2 set-up with the cubes closer together (0.12 m pitch,
     0.07 m gaps), 22 cubes (three corners removed) and a larger table-1 to put cubes aside.
     Goal: the central cube (blue) on table-2; top grasps disabled. 0.20 m tall blocks, for the
     reason given in hampered.xml. -->
<world version="1" name="close_quarters">
  <robot x="0" y="0" yaw="0"/>
  <planner seed="11" optimal="false" time_budget="900" top_grasp="false" side_grasp="true" max_iterations="80"/>
  <table name="table-1">
    <size width="1.2" depth="0.9" height="0.72"/>
    <position x="1.3" y="0" z="0"/>
  </table>
  <table name="table-2">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="0" y="1.6" z="0"/>
    <orientation yaw="1.5707963"/>
  </table>
  <object>
    <name name="cube1"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="-0.12" y="-0.24" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube2"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0" y="-0.24" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube3"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.12" y="-0.24" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube4"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="-0.24" y="-0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube5"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="-0.12" y="-0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube6"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0" y="-0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube7"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.12" y="-0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube8"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.24" y="-0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube9"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="-0.24" y="0" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube10"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="-0.12" y="0" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube11"/>
    <color r="0.2" g="0.4" b="1"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0" y="0" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube12"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.12" y="0" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube13"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.24" y="0" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube14"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="-0.24" y="0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube15"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="-0.12" y="0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube16"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0" y="0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube17"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.12" y="0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube18"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.24" y="0.12" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube19"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="-0.12" y="0.24" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube20"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0" y="0.24" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube21"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.12" y="0.24" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="cube22"/>
    <color r="1" g="0.1882" b="0.1882"/>
    <size x="0.05" y="0.05" z="0.2"/>
    <position x="0.24" y="0.24" z="0.1"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <goal>(attached_to cube11 table-2)</goal>
</world>
