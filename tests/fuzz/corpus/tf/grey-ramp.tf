# Grey ramp: colour and opacity rise linearly with the value.
0 0 0 0 0
1 1 1 1 1
