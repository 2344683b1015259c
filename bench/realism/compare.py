"""Compares our render with Cycles' by NVIDIA FLIP, for bench/realism.bench.ts.

Usage: python compare.py OURS.png CYCLES_DIR REF_SPP SIDE_BY_SIDE.png [SPP...]
CYCLES_DIR holds cycles_render.py's cycles-SPP.npy (linear light) and
hair-mask.npy. Both images go through our display curve (display.py): ours
already has, Cycles' is displayed here. Prints one JSON line per image
compared with the reference (Cycles at REF_SPP): "image" (ours, or cycles-SPP),
"flip" (mean FLIP over the frame) and "flipHair" (mean over the hair's pixels),
then one line with the mask's share of the frame. Writes the side-by-side
PNG: ours | Cycles at REF_SPP | FLIP's error map (magma).
"""
import json
import os
import struct
import sys
import zlib

import flip_evaluator as flip
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from display import display  # noqa: E402

# Hair covers a pixel where the hair alone (head held out) has at least this alpha.
MASK_COVERAGE = 0.5


def hair_mask(coverage):
    """The pixels the hair covers; refuses a mask that is empty or the whole frame, which would make flipHair meaningless."""
    mask = coverage >= MASK_COVERAGE
    if not mask.any() or mask.all():
        sys.exit(f"compare.py: the hair mask covers {mask.mean():.0%} of the frame; the hair is missing or fills the view")
    return mask


def write_png(path, rgb):
    """An 8-bit RGB PNG of `rgb` (rows from the top, values 0..1)."""
    h, w, _ = rgb.shape
    data = np.clip(np.round(rgb * 255), 0, 255).astype(np.uint8)
    raw = b"".join(b"\0" + data[y].tobytes() for y in range(h))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path + ".tmp", "wb") as f:
        f.write(png)
    os.replace(path + ".tmp", path)


def main():
    if len(sys.argv) < 5:
        sys.exit("usage: compare.py OURS.png CYCLES_DIR REF_SPP SIDE_BY_SIDE.png [SPP...]")
    ours_path, cycles_dir, ref_spp, side_path = sys.argv[1:5]
    ours = flip.load(ours_path)[..., :3].astype(np.float32)
    reference = display(np.load(os.path.join(cycles_dir, f"cycles-{ref_spp}.npy")))
    if ours.shape != reference.shape:
        sys.exit(f"compare.py: {ours_path} is {ours.shape[1]}x{ours.shape[0]}, Cycles' render {reference.shape[1]}x{reference.shape[0]}")
    mask = hair_mask(np.load(os.path.join(cycles_dir, "hair-mask.npy")))
    error_map = None
    tests = [("ours", ours)] + [(f"cycles-{s}", display(np.load(os.path.join(cycles_dir, f"cycles-{s}.npy")))) for s in sys.argv[5:]]
    for name, image in tests:
        errors, mean, _ = flip.evaluate(reference, image, "LDR", applyMagma=False)
        errors = errors.reshape(errors.shape[:2])
        print(json.dumps({"image": name, "flip": round(float(mean), 4), "flipHair": round(float(errors[mask].mean()), 4)}), flush=True)
        if name == "ours":
            error_map, _, _ = flip.evaluate(reference, image, "LDR")
    print(json.dumps({"maskShare": round(float(mask.mean()), 4)}))
    write_png(side_path, np.concatenate([ours, reference, error_map[..., :3]], axis=1))


if __name__ == "__main__":
    main()
