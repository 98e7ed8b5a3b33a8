<world version="1">
  <object><name name="café"/><size x="0.05" y="0.05" z="0.05"/><shape shape="box"/></object>
</world>
