- name: a
  len: 1
- name: b
  len: !millimeters 20
