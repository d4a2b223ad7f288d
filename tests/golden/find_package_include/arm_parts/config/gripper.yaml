finger_length: 0.05
finger_gap: 0.04
