# Marschner-Lobb: a tent around the 0.5 level set (the ripples stay visible).
0.00 0 0 0 0
0.30 0.9 0.8 0.6 0
0.50 1.0 1.0 1.0 0.5
0.70 0.6 0.8 0.9 0
1.00 0 0 0 0
