# ±e1, ±e2, ±e3: force-closure
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
