#!/usr/bin/env python3
"""A NumPy-only segmenter for orchard-bench's external protocol: colour plus depth geometry.

    python3 numpy_segmenter.py [--grass-height 0.45] [--min-green 12]

Per pixel, deterministic, no model file:
  1. Sky: no depth return (NaN) when depth is sent, else bright blue-dominant pixels -> background.
  2. Green: excess green 2G - R - B above --min-green and G > R (grass, weeds, bushes, canopy;
     the soil has some excess green too, but R > G).
  3. With depth and intrinsics (HELLO's fx fy cx cy): back-project every pixel, fit the ground
     plane to the non-green pixels of the lower image (least squares, iterated on the inliers),
     and take each pixel's height above it. Green below --grass-height -> traversable, green
     above -> obstacle (bush, canopy); non-green higher than --obstacle-height -> obstacle (trunk,
     rock, post); the rest (ground) -> background.
  4. Without depth: green -> traversable; dark green (canopy, bush shade) and red-brown
     (trunks) -> obstacle; the rest background.
It replies a class image. It need not be good: it is the test client and a template.
"""

import argparse
import os
import sys

# One BLAS thread, set before NumPy loads (and over any inherited value): the plane fit's SVD then
# sums in one order whatever the machine, so the masks (and the harness's numbers) are the same
# with any --jobs.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import numpy as np  # noqa: E402

import ob_segmenter as obs


class ColourDepthSegmenter:
    def __init__(self, grass_height, obstacle_height, min_green, null=False):
        self.null = null  # reply background without looking: the protocol's cost alone
        self.grass_height = grass_height  # [m] above the ground plane
        self.obstacle_height = obstacle_height  # [m]
        self.min_green = min_green  # excess green, 0..510
        self.intrinsics = None  # fx, fy, cx, cy [px]

    def on_hello(self, hello):
        if hello.fx > 0 and hello.fy > 0:
            self.intrinsics = (hello.fx, hello.fy, hello.cx, hello.cy)

    def ground_heights(self, depth, ground_candidates):
        """Height of every pixel above the fitted ground plane [m] (NaN where unknown), or None."""
        fx, fy, cx, cy = self.intrinsics
        h, w = depth.shape
        v, u = np.mgrid[0:h, 0:w].astype(np.float32)
        z = depth
        pts = np.stack([(u - cx) * z / fx, (v - cy) * z / fy, z], axis=-1)  # optical frame [m]
        sel = ground_candidates & np.isfinite(z) & (z > 0)
        sel[: h // 2] = False  # the ground lies in the lower half
        p = pts[sel].astype(np.float64)
        if len(p) < 50:
            return None
        # Plane n.x = d; camera y points down, so the ground's normal is near -y. Start with all
        # candidates, then refit on the points within 5 cm, twice.
        keep = np.ones(len(p), bool)
        for _ in range(3):
            q = p[keep]
            centre = q.mean(axis=0)
            _, _, vt = np.linalg.svd(q - centre, full_matrices=False)
            n = vt[2]
            if n[1] > 0:  # up is -y in the optical frame
                n = -n
            dist = (p - centre) @ n
            keep = np.abs(dist) < 0.05
            if keep.sum() < 50:
                break
        heights = (pts.astype(np.float64) - centre) @ n
        return heights.astype(np.float32)

    def segment(self, frame):
        if self.null:
            return np.full((frame.height, frame.width), obs.BACKGROUND, np.uint8)
        rgb = frame.rgb.astype(np.int16)
        r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
        exg = 2 * g - r - b
        bright = (r + g + b) / 3.0
        green = (exg > self.min_green) & (g > r + 3)  # the soil is yellow-brown: R > G
        classes = np.full((frame.height, frame.width), obs.BACKGROUND, np.uint8)
        if frame.depth is not None:
            sky = ~np.isfinite(frame.depth) | (frame.depth <= 0)
        else:
            sky = (b > r + 25) & (b >= g) & (bright > 120)

        heights = None
        if frame.depth is not None and self.intrinsics is not None:
            heights = self.ground_heights(frame.depth, ~green & ~sky)
        if heights is not None:
            known = np.isfinite(heights)
            tall = known & (heights > self.grass_height)
            classes[green & ~tall] = obs.TRAVERSABLE
            classes[green & tall] = obs.OBSTACLE
            classes[~green & known & (heights > self.obstacle_height)] = obs.OBSTACLE
        else:
            classes[green] = obs.TRAVERSABLE
            classes[green & (bright < 35)] = obs.OBSTACLE  # deep shade: canopy, bush cores
            classes[(r > g + 25) & (g > b) & (bright < 110)] = obs.OBSTACLE  # red-brown bark
        classes[sky] = obs.BACKGROUND
        return classes


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grass-height", type=float, default=0.45, help="[m] green above this is an obstacle")
    ap.add_argument("--obstacle-height", type=float, default=0.12, help="[m] non-green above this is an obstacle")
    ap.add_argument("--min-green", type=int, default=12, help="excess green 2G-R-B of vegetation")
    ap.add_argument("--null", action="store_true",
                    help="reply all background without segmenting (measures the protocol's cost from Python)")
    ap.add_argument("--timing", action="store_true", help="write each frame's segment() time to stderr")
    args = ap.parse_args(argv)
    seg = ColourDepthSegmenter(args.grass_height, args.obstacle_height, args.min_green, args.null)
    return obs.serve(seg.segment, name="numpy-colour-depth", reply="classes", on_hello=seg.on_hello,
                     timing=args.timing)


if __name__ == "__main__":
    sys.exit(main())
