#!/usr/bin/env python3
"""liondance against Blender's Cycles on one glTF scene (a bench script, not a test).

    bench/cycles/compare.py [--install] [--runs 3] [--spp 64] [--ref-spp 1024] [--threads 2]

Renders bench/cycles/make_scene.py's scene (a ground, 20 pillars, an emissive quad as the only
light, diffuse materials) at 640x360, `--spp` samples, 8 bounces, no denoising, no adaptive
sampling, no clamping, with both renderers, as interleaved repeated runs (ours, Cycles, ours,
Cycles, ...: these machines are noisy, so each pair sees the same load). Prints
- the render-time ratio ours / Cycles (median over runs; render time only, not start-up),
- each image's RMSE against a high-spp reference of ours (`--ref-spp`),
- the mean difference between our reference and a Cycles render at the same high spp,
  per channel, relative to the mean.
Images are compared in linear Rec.709, Cycles' working space. By default ours renders in it too
(the repo's OCIO config with its scene_linear role set to linear Rec.709), so both multiply
colours in the same RGB basis; `--working-space acescg` renders in ACEScg and converts the EXR,
which shifts saturated multi-bounce light by about 1 % (a different basis, not an error).
`--install` installs Blender 3.4 and numpy from Debian first.
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HERE = os.path.join(ROOT, "bench", "cycles")
OCIO = os.path.join(ROOT, "render", "ocio", "config.ocio")


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"compare: {' '.join(cmd)} failed ({r.returncode}):\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    return r.stdout + r.stderr


def ours(liondance, scene, out, spp, a, seed=0):
    run([liondance, "render-gltf", scene, "-o", out, "--spp", str(spp), "--width",
         str(a.width), "--height", str(a.height), "--bounces", str(a.bounces),
         "--threads", str(a.threads), "--seed", str(seed), "--quiet", "--ocio", a.ocio])
    info = run(["oiiotool", "--info", "-v", out])
    m = re.search(r"liondance:renderSeconds: ([0-9.eE+-]+)", info)
    if not m:
        sys.exit("compare: no liondance:renderSeconds in " + out + ":\n" + info[-2000:])
    # Linear Rec.709 RGB for comparison with Cycles.
    lin = out.replace(".exr", ".lin709.exr")
    convert = ["--colorconvert", "ACEScg", "Linear Rec.709 (sRGB)"] if a.working_space == "acescg" else []
    run(["oiiotool", "--colorconfig", OCIO, out, "--ch", "R,G,B", *convert, "-o", lin])
    return float(m.group(1)), lin


def cycles(scene, out, spp, a, seed=0):
    text = run(["blender", "-b", "--factory-startup", "-noaudio", "--python-exit-code", "1", "-P",
                os.path.join(HERE, "cycles_render.py"), "--", scene, out, "--spp", str(spp),
                "--width", str(a.width), "--height", str(a.height), "--bounces", str(a.bounces),
                "--threads", str(a.threads), "--seed", str(seed)])
    m = re.search(r"cycles_render_seconds\s+([0-9.]+)", text)
    rgb = out.replace(".exr", ".rgb.exr")
    run(["oiiotool", out, "--ch", "R,G,B", "-o", rgb])
    return float(m.group(1)), rgb


def rmse(a, b):
    r = subprocess.run(["idiff", a, b], capture_output=True, text=True)
    m = re.search(r"RMS error = ([0-9.eE+-]+)", r.stdout)
    if not m:
        sys.exit("compare: idiff gave no RMS error:\n" + r.stdout + r.stderr)
    return float(m.group(1))


def means(img):
    text = run(["oiiotool", img, "--printstats"])
    m = re.search(r"Stats Avg: ([0-9.eE+-]+) ([0-9.eE+-]+) ([0-9.eE+-]+)", text)
    return [float(v) for v in m.groups()]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--install", action="store_true")
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--spp", type=int, default=64)
    p.add_argument("--ref-spp", type=int, default=1024)
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=360)
    p.add_argument("--bounces", type=int, default=8)
    p.add_argument("--threads", type=int, default=os.cpu_count() or 2)
    p.add_argument("--liondance", default=os.path.join(ROOT, "build", "bin", "liondance"))
    p.add_argument("--working-space", choices=["rec709", "acescg"], default="rec709")
    p.add_argument("--keep", help="keep the images in this folder")
    a = p.parse_args()
    if a.install:
        subprocess.run(["sudo"] * (os.geteuid() != 0) + ["apt-get", "install", "-y",
                        "--no-install-recommends", "blender", "python3-numpy"], check=True)
    if not shutil.which("blender"):
        sys.exit("compare: blender not found (run with --install)")

    work = a.keep or tempfile.mkdtemp(prefix="liondance-cycles-")
    os.makedirs(work, exist_ok=True)
    scene = os.path.join(work, "scene.glb")
    a.ocio = OCIO
    if a.working_space == "rec709":
        a.ocio = os.path.join(work, "lin709.ocio")
        with open(OCIO) as f:
            text = f.read()
        with open(a.ocio, "w") as f:
            f.write(re.sub(r"(?m)^(  scene_linear:).*$", r"\1 Linear Rec.709 (sRGB)", text))
    run([sys.executable, os.path.join(HERE, "make_scene.py"), scene])

    print(f"scene {scene}: {a.width}x{a.height}, {a.spp} spp, {a.bounces} bounces, "
          f"{a.threads} threads, {a.runs} interleaved runs; reference {a.ref_spp} spp; "
          f"our working space {a.working_space}")
    # Another seed than the timed runs: the reference must not share their samples.
    _, ref = ours(a.liondance, scene, os.path.join(work, "ours_ref.exr"), a.ref_spp, a, seed=7)
    t_ours, t_cy, e_ours, e_cy = [], [], [], []
    for i in range(a.runs):
        t, img = ours(a.liondance, scene, os.path.join(work, f"ours_{i}.exr"), a.spp, a)
        t_ours.append(t)
        e_ours.append(rmse(img, ref))
        t, img = cycles(scene, os.path.join(work, f"cycles_{i}.exr"), a.spp, a)
        t_cy.append(t)
        e_cy.append(rmse(img, ref))
        print(f"run {i + 1}: ours {t_ours[-1]:.2f} s rmse {e_ours[-1]:.5f} | "
              f"cycles {t_cy[-1]:.2f} s rmse {e_cy[-1]:.5f}", flush=True)
    _, cy_ref = cycles(scene, os.path.join(work, "cycles_ref.exr"), a.ref_spp, a, seed=7)

    mo, mc = statistics.median(t_ours), statistics.median(t_cy)
    ro, rc = statistics.median(e_ours), statistics.median(e_cy)
    print(f"render time: ours {mo:.2f} s, cycles {mc:.2f} s, ratio ours/cycles {mo / mc:.3f}")
    print(f"rmse vs our {a.ref_spp}-spp reference: ours {ro:.5f}, cycles {rc:.5f}, "
          f"ratio ours/cycles {ro / rc:.3f}")
    m_ours, m_cy = means(ref), means(cy_ref)
    rel = [(o - c) / c for o, c in zip(m_ours, m_cy)]
    print("converged means (R G B): ours " + " ".join(f"{v:.5f}" for v in m_ours) +
          ", cycles " + " ".join(f"{v:.5f}" for v in m_cy) +
          ", relative difference " + " ".join(f"{100 * v:+.2f}%" for v in rel))
    print(f"converged rmse ours vs cycles at {a.ref_spp} spp: {rmse(ref, cy_ref):.5f}")
    if not a.keep:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
