# Electric potential (builtin:efield): 0.5 is zero potential; blue negative, red positive.
0.00 0.1 0.2 1.0 0.6
0.15 0.2 0.4 1.0 0.15
0.30 0.3 0.6 1.0 0.0
0.70 1.0 0.6 0.3 0.0
0.85 1.0 0.4 0.2 0.15
1.00 1.0 0.2 0.1 0.6
