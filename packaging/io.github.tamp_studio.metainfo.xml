<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.tamp_studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>Apache-2.0</project_license>
  <name>tamp-studio</name>
  <summary>Task-and-motion planning studio for the TIAGo robot</summary>
  <description>
    <p>
      tamp-studio is a desktop editor and planner for the PAL Robotics TIAGo mobile
      manipulator. Build a tabletop or shelf world, click a goal, and watch a
      task-and-motion loop solve it: a PDDL planner proposes a plan, collision-aware
      inverse kinematics and sampling-based motion planning execute it, and geometric
      failures become new facts for replanning.
    </p>
  </description>
  <launchable type="desktop-id">tamp-studio.desktop</launchable>
  <provides>
    <binary>tamp-studio</binary>
    <binary>tamp</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <releases>
    <release version="0.1.0" date="2026-12-12"/>
  </releases>
</component>
