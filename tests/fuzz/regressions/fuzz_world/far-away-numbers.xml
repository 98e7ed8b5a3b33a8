<world version="1">
  <robot x="1e6" y="-1e300" yaw="0"/>
  <planner time_budget="9e18"/>
  <table name="t"><size width="1" depth="1" height="0.7"/><position x="1e300" y="0" z="0"/></table>
</world>
