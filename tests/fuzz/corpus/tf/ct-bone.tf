# CT bone: soft tissue clear, a faint skin layer, bone white and dense.
0.00 0 0 0 0
0.20 0 0 0 0
0.25 0.8 0.5 0.4 0.02
0.35 0.8 0.5 0.4 0.0
0.45 0.9 0.85 0.75 0.0
0.55 0.95 0.9 0.8 0.5
1.00 1 1 1 0.9
