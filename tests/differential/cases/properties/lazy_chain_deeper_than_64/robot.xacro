<?xml version="1.0"?>
<robot name="chain" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- each property uses the one before it first: resolved from the far end past 64 -->
  <xacro:property name="p0" value="3"/>
  <xacro:property name="p1" value="${-p0}"/>
  <xacro:property name="p2" value="${p1 if p1 > 0 else 1 - p1}"/>
  <xacro:property name="p3" value="${fabs(p2)}"/>
  <xacro:property name="p4" value="${p3}"/>
  <xacro:property name="p5" value="${p4 * 1.5}"/>
  <xacro:property name="p6" value="${int(p5) % 7}"/>
  <xacro:property name="p7" value="${(p6) - 2}"/>
  <xacro:property name="p8" value="${float(p7)}"/>
  <xacro:property name="p9" value="${p8 + 0.25}"/>
  <xacro:property name="p10" value="${[p9, 1][0]}"/>
  <xacro:property name="p11" value="${radians(p10)}"/>
  <xacro:property name="p12" value="${p11 + 1}"/>
  <xacro:property name="p13" value="${-p12}"/>
  <xacro:property name="p14" value="${p13 if p13 > 0 else 1 - p13}"/>
  <xacro:property name="p15" value="${fabs(p14)}"/>
  <xacro:property name="p16" value="${p15}"/>
  <xacro:property name="p17" value="${p16 * 1.5}"/>
  <xacro:property name="p18" value="${int(p17) % 7}"/>
  <xacro:property name="p19" value="${(p18) - 2}"/>
  <xacro:property name="p20" value="${float(p19)}"/>
  <xacro:property name="p21" value="${p20 + 0.25}"/>
  <xacro:property name="p22" value="${[p21, 1][0]}"/>
  <xacro:property name="p23" value="${radians(p22)}"/>
  <xacro:property name="p24" value="${p23 + 1}"/>
  <xacro:property name="p25" value="${-p24}"/>
  <xacro:property name="p26" value="${p25 if p25 > 0 else 1 - p25}"/>
  <xacro:property name="p27" value="${fabs(p26)}"/>
  <xacro:property name="p28" value="${p27}"/>
  <xacro:property name="p29" value="${p28 * 1.5}"/>
  <xacro:property name="p30" value="${int(p29) % 7}"/>
  <xacro:property name="p31" value="${(p30) - 2}"/>
  <xacro:property name="p32" value="${float(p31)}"/>
  <xacro:property name="p33" value="${p32 + 0.25}"/>
  <xacro:property name="p34" value="${[p33, 1][0]}"/>
  <xacro:property name="p35" value="${radians(p34)}"/>
  <xacro:property name="p36" value="${p35 + 1}"/>
  <xacro:property name="p37" value="${-p36}"/>
  <xacro:property name="p38" value="${p37 if p37 > 0 else 1 - p37}"/>
  <xacro:property name="p39" value="${fabs(p38)}"/>
  <xacro:property name="p40" value="${p39}"/>
  <xacro:property name="p41" value="${p40 * 1.5}"/>
  <xacro:property name="p42" value="${int(p41) % 7}"/>
  <xacro:property name="p43" value="${(p42) - 2}"/>
  <xacro:property name="p44" value="${float(p43)}"/>
  <xacro:property name="p45" value="${p44 + 0.25}"/>
  <xacro:property name="p46" value="${[p45, 1][0]}"/>
  <xacro:property name="p47" value="${radians(p46)}"/>
  <xacro:property name="p48" value="${p47 + 1}"/>
  <xacro:property name="p49" value="${-p48}"/>
  <xacro:property name="p50" value="${p49 if p49 > 0 else 1 - p49}"/>
  <xacro:property name="p51" value="${fabs(p50)}"/>
  <xacro:property name="p52" value="${p51}"/>
  <xacro:property name="p53" value="${p52 * 1.5}"/>
  <xacro:property name="p54" value="${int(p53) % 7}"/>
  <xacro:property name="p55" value="${(p54) - 2}"/>
  <xacro:property name="p56" value="${float(p55)}"/>
  <xacro:property name="p57" value="${p56 + 0.25}"/>
  <xacro:property name="p58" value="${[p57, 1][0]}"/>
  <xacro:property name="p59" value="${radians(p58)}"/>
  <xacro:property name="p60" value="${p59 + 1}"/>
  <xacro:property name="p61" value="${-p60}"/>
  <xacro:property name="p62" value="${p61 if p61 > 0 else 1 - p61}"/>
  <xacro:property name="p63" value="${fabs(p62)}"/>
  <xacro:property name="p64" value="${p63}"/>
  <xacro:property name="p65" value="${p64 * 1.5}"/>
  <xacro:property name="p66" value="${int(p65) % 7}"/>
  <xacro:property name="p67" value="${(p66) - 2}"/>
  <xacro:property name="p68" value="${float(p67)}"/>
  <xacro:property name="p69" value="${p68 + 0.25}"/>
  <xacro:property name="p70" value="${[p69, 1][0]}"/>
  <xacro:property name="p71" value="${radians(p70)}"/>
  <xacro:property name="p72" value="${p71 + 1}"/>
  <xacro:property name="p73" value="${-p72}"/>
  <xacro:property name="p74" value="${p73 if p73 > 0 else 1 - p73}"/>
  <xacro:property name="p75" value="${fabs(p74)}"/>
  <xacro:property name="p76" value="${p75}"/>
  <xacro:property name="p77" value="${p76 * 1.5}"/>
  <xacro:property name="p78" value="${int(p77) % 7}"/>
  <xacro:property name="p79" value="${(p78) - 2}"/>
  <xacro:property name="p80" value="${float(p79)}"/>
  <xacro:property name="p81" value="${p80 + 0.25}"/>
  <xacro:property name="p82" value="${[p81, 1][0]}"/>
  <xacro:property name="p83" value="${radians(p82)}"/>
  <xacro:property name="p84" value="${p83 + 1}"/>
  <xacro:property name="p85" value="${-p84}"/>
  <xacro:property name="p86" value="${p85 if p85 > 0 else 1 - p85}"/>
  <xacro:property name="p87" value="${fabs(p86)}"/>
  <xacro:property name="p88" value="${p87}"/>
  <xacro:property name="p89" value="${p88 * 1.5}"/>
  <xacro:property name="p90" value="${int(p89) % 7}"/>
  <xacro:property name="p91" value="${(p90) - 2}"/>
  <xacro:property name="p92" value="${float(p91)}"/>
  <xacro:property name="p93" value="${p92 + 0.25}"/>
  <xacro:property name="p94" value="${[p93, 1][0]}"/>
  <xacro:property name="p95" value="${radians(p94)}"/>
  <xacro:property name="p96" value="${p95 + 1}"/>
  <xacro:property name="p97" value="${-p96}"/>
  <xacro:property name="p98" value="${p97 if p97 > 0 else 1 - p97}"/>
  <xacro:property name="p99" value="${fabs(p98)}"/>
  <xacro:property name="p100" value="${p99}"/>
  <xacro:property name="s0" value="x"/>
  <xacro:property name="s1" value="${s0}b"/>
  <xacro:property name="s2" value="${s1}"/>
  <xacro:property name="s3" value="a${s2}"/>
  <xacro:property name="s4" value="${s3}b"/>
  <xacro:property name="s5" value="${s4}"/>
  <xacro:property name="s6" value="a${s5}"/>
  <xacro:property name="s7" value="${s6}b"/>
  <xacro:property name="s8" value="${s7}"/>
  <xacro:property name="s9" value="a${s8}"/>
  <xacro:property name="s10" value="${s9}b"/>
  <xacro:property name="s11" value="${s10}"/>
  <xacro:property name="s12" value="a${s11}"/>
  <xacro:property name="s13" value="${s12}b"/>
  <xacro:property name="s14" value="${s13}"/>
  <xacro:property name="s15" value="a${s14}"/>
  <xacro:property name="s16" value="${s15}b"/>
  <xacro:property name="s17" value="${s16}"/>
  <xacro:property name="s18" value="a${s17}"/>
  <xacro:property name="s19" value="${s18}b"/>
  <xacro:property name="s20" value="${s19}"/>
  <xacro:property name="s21" value="a${s20}"/>
  <xacro:property name="s22" value="${s21}b"/>
  <xacro:property name="s23" value="${s22}"/>
  <xacro:property name="s24" value="a${s23}"/>
  <xacro:property name="s25" value="${s24}b"/>
  <xacro:property name="s26" value="${s25}"/>
  <xacro:property name="s27" value="a${s26}"/>
  <xacro:property name="s28" value="${s27}b"/>
  <xacro:property name="s29" value="${s28}"/>
  <xacro:property name="s30" value="a${s29}"/>
  <xacro:property name="s31" value="${s30}b"/>
  <xacro:property name="s32" value="${s31}"/>
  <xacro:property name="s33" value="a${s32}"/>
  <xacro:property name="s34" value="${s33}b"/>
  <xacro:property name="s35" value="${s34}"/>
  <xacro:property name="s36" value="a${s35}"/>
  <xacro:property name="s37" value="${s36}b"/>
  <xacro:property name="s38" value="${s37}"/>
  <xacro:property name="s39" value="a${s38}"/>
  <xacro:property name="s40" value="${s39}b"/>
  <xacro:property name="s41" value="${s40}"/>
  <xacro:property name="s42" value="a${s41}"/>
  <xacro:property name="s43" value="${s42}b"/>
  <xacro:property name="s44" value="${s43}"/>
  <xacro:property name="s45" value="a${s44}"/>
  <xacro:property name="s46" value="${s45}b"/>
  <xacro:property name="s47" value="${s46}"/>
  <xacro:property name="s48" value="a${s47}"/>
  <xacro:property name="s49" value="${s48}b"/>
  <xacro:property name="s50" value="${s49}"/>
  <xacro:property name="s51" value="a${s50}"/>
  <xacro:property name="s52" value="${s51}b"/>
  <xacro:property name="s53" value="${s52}"/>
  <xacro:property name="s54" value="a${s53}"/>
  <xacro:property name="s55" value="${s54}b"/>
  <xacro:property name="s56" value="${s55}"/>
  <xacro:property name="s57" value="a${s56}"/>
  <xacro:property name="s58" value="${s57}b"/>
  <xacro:property name="s59" value="${s58}"/>
  <xacro:property name="s60" value="a${s59}"/>
  <xacro:property name="s61" value="${s60}b"/>
  <xacro:property name="s62" value="${s61}"/>
  <xacro:property name="s63" value="a${s62}"/>
  <xacro:property name="s64" value="${s63}b"/>
  <xacro:property name="s65" value="${s64}"/>
  <xacro:property name="s66" value="a${s65}"/>
  <xacro:property name="s67" value="${s66}b"/>
  <xacro:property name="s68" value="${s67}"/>
  <xacro:property name="s69" value="a${s68}"/>
  <xacro:property name="s70" value="${s69}b"/>
  <xacro:property name="s71" value="${s70}"/>
  <xacro:property name="s72" value="a${s71}"/>
  <xacro:property name="s73" value="${s72}b"/>
  <xacro:property name="s74" value="${s73}"/>
  <xacro:property name="s75" value="a${s74}"/>
  <xacro:property name="s76" value="${s75}b"/>
  <xacro:property name="s77" value="${s76}"/>
  <xacro:property name="s78" value="a${s77}"/>
  <xacro:property name="s79" value="${s78}b"/>
  <xacro:property name="s80" value="${s79}"/>
  <xacro:property name="s81" value="a${s80}"/>
  <xacro:property name="s82" value="${s81}b"/>
  <xacro:property name="s83" value="${s82}"/>
  <xacro:property name="s84" value="a${s83}"/>
  <xacro:property name="s85" value="${s84}b"/>
  <xacro:property name="s86" value="${s85}"/>
  <xacro:property name="s87" value="a${s86}"/>
  <xacro:property name="s88" value="${s87}b"/>
  <xacro:property name="s89" value="${s88}"/>
  <xacro:property name="s90" value="a${s89}"/>
  <link name="l${p100}"/>
  <link name="${s90}"/>
  <link name="m${p50 + p99}"/>
</robot>
