<?xml version="1.0"?>
<package format="3">
  <name>mini_head_description</name>
  <version>0.0.1</version>
  <description>Test fixture for tamp-studio's package:// resolution (meshes only).</description>
  <maintainer email="dev@tamp-studio.invalid">tamp-studio</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
</package>
