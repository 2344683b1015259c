"""Our renderer's display curve (src/render/hair-renderer.ts DISPLAY, the
WebGPU engine's DISPLAY_WGSL), so Cycles' linear light goes through the same
transform as ours: an exposure curve that never clips, then gamma 2.2.

Usage: python display.py display|undisplay V...  prints the values as JSON.
"""
import json
import sys

import numpy as np

EXPOSURE = 1.3
GAMMA = 2.2


def display(c):
    """Linear light (any shape, >= 0) to display values in 0..1, per channel."""
    return (1.0 - np.exp(-EXPOSURE * np.maximum(c, 0.0))) ** (1.0 / GAMMA)


def undisplay(c):
    """The light that shows as display value c (ours clamps c at 0.999)."""
    return -np.log(1.0 - np.minimum(c, 0.999) ** GAMMA) / EXPOSURE


if __name__ == "__main__":
    f = {"display": display, "undisplay": undisplay}[sys.argv[1]]
    print(json.dumps([float(f(float(v))) for v in sys.argv[2:]]))
