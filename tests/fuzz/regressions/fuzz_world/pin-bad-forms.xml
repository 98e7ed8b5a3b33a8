<world version="1">
<table name="t"><size width="0.8" depth="0.6" height="0.7"/></table>
<object><name name="c"/><size x="0.05" y="0.05" z="0.05"/><position z="0.025"/><reference ref="t"/><shape shape="box"/><graspable graspable="true"/></object>
<goal x="1e999" y="0">(attached_to c t)</goal>
<goal x="" y="0">(attached_to c t)</goal>
<goal surface="" x="0" y="0">(attached_to c t)</goal>
<goal x="0" y="0">(attached_to (c) t)</goal>
<goal x="0" y="0">(attached_to c c)</goal>
<goal x="0" y="0">(attached_to t c)</goal>
</world>
