<robot><unclosed></robot>
