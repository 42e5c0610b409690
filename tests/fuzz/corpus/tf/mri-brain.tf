# MRI head (T1, e.g. Colin27 ch2 and VolPack's brainsmall): faint skin, tissue warm,
# the brightest (white matter, fat) dense.
0.00 0 0 0 0
0.12 0.6 0.35 0.3 0
0.22 0.85 0.6 0.5 0.05
0.35 0.95 0.8 0.7 0.2
0.50 1.0 0.95 0.9 0.5
1.00 1.0 1.0 1.0 0.8
