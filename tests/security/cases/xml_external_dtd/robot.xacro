<?xml version="1.0"?>
<!DOCTYPE robot SYSTEM "file://@SECRET_DIR@/secret.txt">
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><a/></robot>
