<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="p0" value="ab"/>
  <xacro:property name="p1" value="${p0}${p0}" lazy_eval="false"/>
  <xacro:property name="p2" value="${p1}${p1}" lazy_eval="false"/>
  <xacro:property name="p3" value="${p2}${p2}" lazy_eval="false"/>
  <xacro:property name="p4" value="${p3}${p3}" lazy_eval="false"/>
  <xacro:property name="p5" value="${p4}${p4}" lazy_eval="false"/>
  <xacro:property name="p6" value="${p5}${p5}" lazy_eval="false"/>
  <xacro:property name="p7" value="${p6}${p6}" lazy_eval="false"/>
  <xacro:property name="p8" value="${p7}${p7}" lazy_eval="false"/>
  <xacro:property name="p9" value="${p8}${p8}" lazy_eval="false"/>
  <xacro:property name="p10" value="${p9}${p9}" lazy_eval="false"/>
  <xacro:property name="p11" value="${p10}${p10}" lazy_eval="false"/>
  <xacro:property name="p12" value="${p11}${p11}" lazy_eval="false"/>
  <xacro:property name="p13" value="${p12}${p12}" lazy_eval="false"/>
  <xacro:property name="p14" value="${p13}${p13}" lazy_eval="false"/>
  <xacro:property name="p15" value="${p14}${p14}" lazy_eval="false"/>
  <xacro:property name="p16" value="${p15}${p15}" lazy_eval="false"/>
  <xacro:property name="p17" value="${p16}${p16}" lazy_eval="false"/>
  <xacro:property name="p18" value="${p17}${p17}" lazy_eval="false"/>
  <xacro:property name="p19" value="${p18}${p18}" lazy_eval="false"/>
  <xacro:property name="p20" value="${p19}${p19}" lazy_eval="false"/>
  <xacro:property name="p21" value="${p20}${p20}" lazy_eval="false"/>
  <xacro:property name="p22" value="${p21}${p21}" lazy_eval="false"/>
  <xacro:property name="p23" value="${p22}${p22}" lazy_eval="false"/>
  <xacro:property name="p24" value="${p23}${p23}" lazy_eval="false"/>
  <xacro:property name="p25" value="${p24}${p24}" lazy_eval="false"/>
  <xacro:property name="p26" value="${p25}${p25}" lazy_eval="false"/>
  <xacro:property name="p27" value="${p26}${p26}" lazy_eval="false"/>
  <xacro:property name="p28" value="${p27}${p27}" lazy_eval="false"/>
  <xacro:property name="p29" value="${p28}${p28}" lazy_eval="false"/>
  <xacro:property name="p30" value="${p29}${p29}" lazy_eval="false"/>
  <xacro:property name="p31" value="${p30}${p30}" lazy_eval="false"/>
  <xacro:property name="p32" value="${p31}${p31}" lazy_eval="false"/>
  <xacro:property name="p33" value="${p32}${p32}" lazy_eval="false"/>
  <xacro:property name="p34" value="${p33}${p33}" lazy_eval="false"/>
  <xacro:property name="p35" value="${p34}${p34}" lazy_eval="false"/>
  <xacro:property name="p36" value="${p35}${p35}" lazy_eval="false"/>
  <xacro:property name="p37" value="${p36}${p36}" lazy_eval="false"/>
  <xacro:property name="p38" value="${p37}${p37}" lazy_eval="false"/>
  <xacro:property name="p39" value="${p38}${p38}" lazy_eval="false"/>
  <xacro:property name="p40" value="${p39}${p39}" lazy_eval="false"/>
  <link name="${p40}"/>
</robot>
