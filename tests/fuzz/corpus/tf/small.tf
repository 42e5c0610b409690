# v r g b a
0 0 0 0 0
0.5 1 0.5 0 0.25  # a comment

1 1 1 1 1
