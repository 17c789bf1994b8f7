"""The Python package's overhead per object against the CLI, and the batch throughput on a
folder of small meshes against the sum of single runs divided by the cores.

    python crates/fcgrasp-py/bench/python_batch.py --bin target/release/fcgrasp [--objects 200]

(``scripts/bench-python`` builds the release binary and the wheel first.) Prints Markdown
tables for docs/BENCHMARKS.md. Timings are medians of repeated runs, wall clock.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import trimesh

import fcgrasp

REPO = Path(__file__).resolve().parents[3]
DATA = REPO / "crates" / "fcgrasp-cli" / "tests" / "data"
GEOMVIEW = Path("/usr/share/geomview/geom")


def wall(f, repeat):
    """The median wall time of `f()` in milliseconds."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append((time.perf_counter() - t) * 1e3)
    return statistics.median(times)


def run(bin_, *args):
    subprocess.run([bin_, *map(str, args)], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def test_meshes():
    files = [DATA / "c_prism.obj", DATA / "l_plate.obj"]
    for name in ("cube.off", "dodec.off", "icosa.off", "mushroom.off", "abstr.off", "vertcube.off"):
        if (GEOMVIEW / name).exists():
            files.append(GEOMVIEW / name)
    return files


def overhead(bin_, repeat):
    start = wall(lambda: run(bin_, "--version"), repeat)
    print(f"Process start and exit of the CLI (`fcgrasp --version`): {start:.2f} ms\n")
    print("| mesh | triangles | CLI `plan --format json` | CLI minus start | `fcgrasp.plan(path)` | Python overhead | of the CLI's time |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for path in test_meshes():
        cli = wall(lambda: run(bin_, "plan", path, "--format", "json"), repeat)
        py = wall(lambda: fcgrasp.plan(path), repeat)
        work = cli - start
        over = py - work
        tri = fcgrasp.plan(path).stats["triangles"]
        print(f"| {path.name} | {tri} | {cli:.2f} ms | {work:.2f} ms | {py:.2f} ms | {over:+.2f} ms | {100 * over / cli:+.1f} % |")
    print()


def make_folder(folder: Path, n: int):
    rng = np.random.default_rng(7)
    makers = [
        lambda: trimesh.creation.box(extents=rng.uniform(0.5, 3, 3)),
        lambda: trimesh.creation.cylinder(radius=rng.uniform(0.3, 1), height=rng.uniform(0.5, 3), sections=int(rng.integers(6, 20))),
        lambda: trimesh.creation.icosphere(subdivisions=int(rng.integers(1, 3)), radius=rng.uniform(0.5, 2)),
        lambda: trimesh.creation.cone(radius=rng.uniform(0.3, 1), height=rng.uniform(0.5, 2), sections=int(rng.integers(6, 16))),
    ]
    exts = [".obj", ".stl", ".off", ".ply"]
    for k in range(n):
        mesh = makers[k % 4]()
        mesh.apply_transform(trimesh.transformations.random_rotation_matrix(rng.random(3)))
        mesh.export(folder / f"m{k:03d}{exts[(k // 4) % 4]}")


def throughput(bin_, n, repeat):
    cores = os.cpu_count()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "meshes"
        folder.mkdir()
        make_folder(folder, n)
        files = sorted(folder.iterdir())
        tris = [fcgrasp.plan(f, top=1).stats["triangles"] for f in files]
        print(f"{n} meshes of {min(tris)}–{max(tris)} triangles (median {int(np.median(tris))}); {cores} cores.\n")
        singles_cli = sum(wall(lambda: run(bin_, "plan", f, "--format", "json", "--threads", "1"), repeat) for f in files)
        singles_py = sum(wall(lambda: fcgrasp.plan(f, threads=1), repeat) for f in files)
        planning = sum(fcgrasp.plan(f, threads=1).stats["elapsed_ms"] for f in files)
        out = Path(tmp) / "out.jsonl"

        def batch():
            out.unlink(missing_ok=True)
            run(bin_, "batch", folder, "-o", out)

        t_batch = wall(batch, repeat)
        assert len(out.read_text().splitlines()) == n
        t_many = wall(lambda: fcgrasp.plan_many(files), repeat)
        ideal_cli, ideal_py = singles_cli / cores, singles_py / cores
        print("| run | wall | ideal: sum of single runs / cores | ratio |")
        print("|---|---:|---:|---:|")
        print(f"| `fcgrasp batch DIR -o out.jsonl` | {t_batch:.0f} ms | {ideal_cli:.0f} ms (CLI processes, {singles_cli:.0f} ms in all) | {t_batch / ideal_cli:.2f} |")
        print(f"| `fcgrasp.plan_many(files)` | {t_many:.0f} ms | {ideal_py:.0f} ms (`fcgrasp.plan`, {singles_py:.0f} ms in all) | {t_many / ideal_py:.2f} |")
        print(f"\nPlanning alone (the documents' `elapsed_ms`, one thread): {planning:.0f} ms in all, {planning / cores:.0f} ms / core.")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin", required=True)
    parser.add_argument("--objects", type=int, default=200)
    parser.add_argument("--repeat", type=int, default=9)
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f}\n")
    overhead(args.bin, args.repeat)
    throughput(args.bin, args.objects, max(3, args.repeat // 3))
    print(f"\nload average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    sys.exit(main())
