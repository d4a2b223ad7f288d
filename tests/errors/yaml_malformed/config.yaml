mass: 1.5
size:
  x: 0.2
  y: [0.1, 0.3
  z: 0.1
