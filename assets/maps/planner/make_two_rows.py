#!/usr/bin/env python3
"""Writes two_rows.pgm: a 10 m x 6 m map_server map at 0.05 m/pixel with two tree rows along x
(trunks 0.3 m square every 1.5 m, rows at y = 1.5 m and 4.5 m, 2.5 m headlands) and a border
wall. Black = occupied, white = free (trinary). Run from this folder."""

W, H, RES = 200, 120, 0.05
img = [[254] * W for _ in range(H)]  # row 0 = top of the map (largest y)


def fill(x0, y0, x1, y1):
    """Occupies the world box [x0, x1] x [y0, y1] [m]."""
    for py in range(H):
        y = (H - 1 - py + 0.5) * RES
        for px in range(W):
            x = (px + 0.5) * RES
            if x0 <= x <= x1 and y0 <= y <= y1:
                img[py][px] = 0


fill(0.0, 0.0, 10.0, 0.05)
fill(0.0, 5.95, 10.0, 6.0)
fill(0.0, 0.0, 0.05, 6.0)
fill(9.95, 0.0, 10.0, 6.0)
for row_y in (1.5, 4.5):
    x = 2.5
    while x <= 7.5 + 1e-9:
        fill(x - 0.15, row_y - 0.15, x + 0.15, row_y + 0.15)
        x += 1.5

with open("two_rows.pgm", "wb") as f:
    f.write(b"P5\n%d %d\n255\n" % (W, H))
    f.write(bytes(v for row in img for v in row))
