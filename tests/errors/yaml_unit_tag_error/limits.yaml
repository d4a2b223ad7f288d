lower: !degrees -90
upper: !degrees ninety
