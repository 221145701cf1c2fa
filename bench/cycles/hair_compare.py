#!/usr/bin/env python3
"""Our hair BSDF against Cycles' Principled Hair BSDF on one strand (a bench script, not a test).

    bench/cycles/hair_compare.py [--spp 1024] [--build build]

Renders bench/cycles/hair_strand.cpp's scene (a straight strand of radius 0.25 m filling the
view, a sun of irradiance 1, black world; Cycles: the same with bench/cycles/
hair_strand_cycles.py) for a few absorptions, roughnesses and sun directions, including a sun
behind the strand (TT) and one low at its side. Both models are Chiang et al. 2016 with pbrt's
roughness mappings, so the images should agree up to noise. Prints per configuration the mean
of each channel for both and their ratio, and the largest difference of the row profile
(rows are across the fibre, so this compares the lobes' azimuthal and longitudinal shape),
relative to the brightest row.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HERE = os.path.join(ROOT, "bench", "cycles")

# sigma_a (per radius), beta_m, beta_n, cuticle tilt (degrees), sun elevation above the view
CONFIGS = [
    ("brown, sun 60 deg up", (0.5447, 0.9061, 1.781), 0.3, 0.3, 2, 60),
    ("blond, sun behind (TT)", (0.08, 0.15, 0.35), 0.25, 0.4, 2, 160),
    ("dark, rough, sun low", (1.5, 2.5, 4.0), 0.6, 0.7, 3, 15),
]


def profile(image):
    w, h, rgb = image["width"], image["height"], image["rgb"]
    return [[sum(rgb[3 * (y * w + x) + c] for x in range(w)) / w for c in range(3)]
            for y in range(h)]


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"hair_compare: {' '.join(cmd)} failed:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--spp", type=int, default=1024)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    args = ap.parse_args()
    ours_exe = os.path.join(args.build, "bin", "hair_strand")
    tmp = tempfile.mkdtemp()
    for name, sigma, bm, bn, alpha, elevation in CONFIGS:
        params = [str(args.spp)] + [str(v) for v in sigma] + [str(bm), str(bn), str(alpha),
                                                               str(elevation)]
        ours_json, cycles_json = os.path.join(tmp, "ours.json"), os.path.join(tmp, "cycles.json")
        run([ours_exe, ours_json] + params)
        run(["blender", "-b", "--factory-startup", "-noaudio", "--python-exit-code", "1", "-P",
             os.path.join(HERE, "hair_strand_cycles.py"), "--", cycles_json] + params)
        a, b = profile(json.load(open(ours_json))), profile(json.load(open(cycles_json)))
        h = len(a)
        means = [(sum(r[c] for r in a) / h, sum(r[c] for r in b) / h) for c in range(3)]
        peak = max(max(r) for r in b)
        worst = max(abs(a[y][c] - b[y][c]) for y in range(h) for c in range(3)) / peak
        print(f"{name}: mean R G B ours {means[0][0]:.5f} {means[1][0]:.5f} {means[2][0]:.5f}, "
              f"Cycles {means[0][1]:.5f} {means[1][1]:.5f} {means[2][1]:.5f}, ratio "
              + " ".join(f"{m[0] / m[1]:.3f}" for m in means)
              + f"; largest row difference {100 * worst:.1f} % of the brightest row")


if __name__ == "__main__":
    main()
