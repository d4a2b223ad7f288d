a: !degrees 90
b: !degrees 45*2
c: !degrees -180
