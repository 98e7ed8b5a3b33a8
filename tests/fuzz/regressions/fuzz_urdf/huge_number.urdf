<robot name="r"><link name="a"><visual><geometry><box size="1e400 1 1"/></geometry></visual></link></robot>
