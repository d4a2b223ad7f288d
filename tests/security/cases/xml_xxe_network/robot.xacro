<?xml version="1.0"?>
<!DOCTYPE robot [<!ENTITY x SYSTEM "http://127.0.0.1:9/x">]>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><a>&x;</a></robot>
