<?xml version="1.0"?>
<robot name="plain">
    <link name="base_link">
        <visual>
            <geometry><box size="1 1 1"/></geometry>
        </visual>
    </link>
    <joint name="j" type="fixed"><parent link="base_link"/><child link="c"/></joint>
    <link name="c"/>
</robot>
