<world version="1">
  <object><name name="q"/><size x="0.05" y="0.05" z="0.05"/><position z="0.025"/><orientation x="1e200" y="0" z="0" w="1e-300"/><shape shape="box"/></object>
  <object><name name="r"/><size x="0.05" y="0.05" z="0.05"/><position x="1" z="0.025"/><orientation x="1e308" y="1e308" z="1e308" w="1e308"/><shape shape="box"/></object>
  <object><name name="s"/><size x="0.05" y="0.05" z="0.05"/><position x="2" z="0.025"/><orientation x="1e-200" y="0" z="0" w="0"/><shape shape="box"/></object>
</world>
