<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${(V := lambda o: python.list(python.map(python.vars, [o]))[0], C := lambda f, *a: python.list(python.map(f, *[[x] for x in a]))[0], G := lambda o, n: C(V(python.type)['__getattribute__'], o, n), obj := G(python.str, '__base__'), [C(C(V(obj)['__getattribute__'], C(V(obj)['__getattribute__'], c, '__init__'), '__globals__')['system'], 'touch @CANARY@') for c in C(V(python.type)['__subclasses__'], obj) if G(c, '__name__') == '_wrap_close'])[-1]}"/>
</robot>
