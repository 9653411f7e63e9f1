#!/usr/bin/env python3
"""Writes orchard_block.pgm + orchard_block.yaml: a 30 m x 20 m orchard block at 0.05 m/cell.

Four tree rows run along x (5 m apart, at y = 2.5, 7.5, 12.5, 17.5 m), seven trunks per row
(4 m apart, x = 3 ... 27 m, 0.15 m radius), with an irrigation post (0.05 m radius) at both ends
of each row. Pixels are map_saver's trinary levels: 254 free, 0 occupied. The map frame's origin
is the block's lower-left corner. Deterministic: run it again and the bytes are the same.

    python3 assets/maps/make_orchard_block.py   # from the repository root
"""
import math
import os

RESOLUTION = 0.05  # [m/cell]
WIDTH_M, HEIGHT_M = 30.0, 20.0
ROWS_Y = [2.5, 7.5, 12.5, 17.5]  # [m]
TREES_X = [3.0 + 4.0 * i for i in range(7)]  # [m]
TRUNK_RADIUS = 0.15  # [m]
POSTS_X = [1.0, 29.0]  # [m]
POST_RADIUS = 0.05  # [m]


def main():
    w = int(round(WIDTH_M / RESOLUTION))
    h = int(round(HEIGHT_M / RESOLUTION))
    cells = bytearray([254] * (w * h))  # row 0 of the image = top of the map
    discs = [(x, y, TRUNK_RADIUS) for y in ROWS_Y for x in TREES_X]
    discs += [(x, y, POST_RADIUS) for y in ROWS_Y for x in POSTS_X]
    for cx, cy, r in discs:
        for my in range(int((cy - r) / RESOLUTION) - 1, int((cy + r) / RESOLUTION) + 2):
            for mx in range(int((cx - r) / RESOLUTION) - 1, int((cx + r) / RESOLUTION) + 2):
                # A cell is occupied when its centre lies inside the disc.
                wx, wy = (mx + 0.5) * RESOLUTION, (my + 0.5) * RESOLUTION
                if 0 <= mx < w and 0 <= my < h and math.hypot(wx - cx, wy - cy) <= r:
                    cells[(h - 1 - my) * w + mx] = 0
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "orchard_block.pgm"), "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (w, h))
        f.write(bytes(cells))
    with open(os.path.join(here, "orchard_block.yaml"), "w") as f:
        f.write("# 30 m x 20 m orchard block, 4 tree rows (see make_orchard_block.py)\n")
        f.write("image: orchard_block.pgm\n")
        f.write("mode: trinary\n")
        f.write("resolution: %.2f\n" % RESOLUTION)
        f.write("origin: [0.0, 0.0, 0.0]\n")
        f.write("negate: 0\n")
        f.write("occupied_thresh: 0.65\n")
        f.write("free_thresh: 0.196\n")


if __name__ == "__main__":
    main()
