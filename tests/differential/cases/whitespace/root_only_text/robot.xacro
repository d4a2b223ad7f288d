<robot name="r">hello</robot>
