t: true
n: null
y: yes
s: '007'
f: 1.0e+3
e: 1e3
