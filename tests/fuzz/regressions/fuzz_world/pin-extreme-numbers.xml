<world version="1">
<table name="t"><size width="0.8" depth="0.6" height="0.7"/></table>
<object><name name="c"/><size radius="0.02" height="0.05"/><position z="0.025"/><reference ref="t"/><shape shape="cylinder"/><graspable graspable="true"/></object>
<object><name name="d"/><size x="0.05" y="0.02" z="0.05"/><position x="0.2" z="0.025"/><reference ref="t"/><shape shape="box"/><graspable graspable="true"/></object>
<goal surface="top" x="-0" y="1e-320" yaw="1e308">(attached_to c t)</goal>
<goal x="0.1" y="0.1" yaw="-0" extra="1">(attached_to  d   t )</goal>
<goal>(attached_to c t)</goal>
</world>
