# 30 m x 20 m orchard block, 4 tree rows (see make_orchard_block.py)
image: orchard_block.pgm
mode: trinary
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
