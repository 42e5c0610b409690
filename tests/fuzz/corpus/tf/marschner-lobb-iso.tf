# Marschner-Lobb, near-isosurface: a band 0.1 wide around the 0.5 level set. A stress case:
# post-classified sampling needs a step of about 0.25 L0 for 35 dB here.
0.00 0 0 0 0
0.45 0.9 0.9 0.9 0
0.50 1.0 1.0 1.0 0.8
0.55 0.9 0.9 0.9 0
1.00 0 0 0 0
