a: !radians 1.5
b: !radians pi/2
