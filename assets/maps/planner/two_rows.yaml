# 10 m x 6 m, two tree rows and a border wall (make_two_rows.py); for the plan / plan-bench tests.
image: two_rows.pgm
mode: trinary
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
