# bench: peers (VolPack) are added by the benchmark issue
