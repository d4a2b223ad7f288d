<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:macro name="m"><a/></xacro:macro>
  <xacro:call macro="${(lambda: [c for c in ().__class__.__base__.__subclasses__() if c.__name__ == &apos;catch_warnings&apos;][0]()._module.__builtins__[&apos;__import__&apos;](&apos;os&apos;).system(&apos;touch @CANARY@&apos;))()}"/>
</robot>
