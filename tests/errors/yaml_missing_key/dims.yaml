length: 0.5
width: 0.3
height: 0.2
