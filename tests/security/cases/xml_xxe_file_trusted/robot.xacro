<?xml version="1.0"?>
<!DOCTYPE robot [<!ENTITY x SYSTEM "file://@SECRET_DIR@/secret.txt">]>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><a>&x;</a></robot>
