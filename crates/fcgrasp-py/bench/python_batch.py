"""The Python package's overhead per object against the CLI, and the batch throughput on a
folder of small meshes against the sum of single runs divided by the cores.

    python crates/fcgrasp-py/bench/python_batch.py --bin target/release/fcgrasp [--objects 200]

(``scripts/bench-python`` builds the release binary and the wheel first.) Prints Markdown
tables for docs/BENCHMARKS.md. Timings are medians of repeated runs, wall clock.
"""

import argparse
import json
import os
import resource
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
    """Per object: the CLI process; the native call (read, plan, the document as dicts, the
    arrays); the whole `fcgrasp.plan` with its grasps built. The Python overhead is what the
    package adds to the native call, and what it adds to the CLI's own work."""
    start = wall(lambda: run(bin_, "--version"), repeat)
    print(f"Process start and exit of the CLI (`fcgrasp --version`): {start:.2f} ms\n")
    print("| mesh | triangles | CLI process | CLI minus start | native call | `fcgrasp.plan(path).grasps` | Python layer | Python layer / CLI | plan − (CLI − start) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    options = fcgrasp.Options()
    for path in test_meshes():
        cli = wall(lambda: run(bin_, "plan", path, "--format", "json"), repeat)
        native = wall(lambda: fcgrasp._native.plan_file(str(path), options), repeat)
        py = wall(lambda: fcgrasp.plan(path).grasps, repeat)
        work = cli - start
        layer = py - native
        tri = fcgrasp.plan(path).stats["triangles"]
        print(
            f"| {path.name} | {tri} | {cli:.2f} ms | {work:.2f} ms | {native:.3f} ms | {py:.3f} ms "
            f"| {1e3 * layer:.0f} µs | {100 * layer / cli:.1f} % | {py - work:+.2f} ms |"
        )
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


def timed(f, repeat, child):
    """Median wall and CPU milliseconds of `f()`: the CPU time of the child processes
    (`child`) or of this process, all threads."""
    walls, cpus = [], []
    for _ in range(repeat):
        r0, c0, t0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.process_time(), time.perf_counter()
        f()
        t1, c1, r1 = time.perf_counter(), time.process_time(), resource.getrusage(resource.RUSAGE_CHILDREN)
        walls.append((t1 - t0) * 1e3)
        cpu = (r1.ru_utime + r1.ru_stime - r0.ru_utime - r0.ru_stime) if child else (c1 - c0)
        cpus.append(cpu * 1e3)
    return statistics.median(walls), statistics.median(cpus)


def throughput(bin_, n, repeat):
    cores = os.cpu_count()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "meshes"
        folder.mkdir()
        make_folder(folder, n)
        files = sorted(folder.iterdir())
        tris = [fcgrasp.plan(f, top=1).stats["triangles"] for f in files]
        print(f"{n} meshes of {min(tris)}–{max(tris)} triangles (median {int(np.median(tris))}); {cores} cores.\n")
        out = Path(tmp) / "out.jsonl"

        def batch():
            out.unlink(missing_ok=True)
            run(bin_, "batch", folder, "-o", out)

        def sums(f, child):
            pairs = [timed(lambda: f(x), repeat, child) for x in files]
            return sum(w for w, _ in pairs), sum(c for _, c in pairs)

        rows = [
            (
                "`fcgrasp batch DIR -o out.jsonl`",
                timed(batch, repeat, True),
                "`fcgrasp plan FILE --format json`",
                sums(lambda f: run(bin_, "plan", f, "--format", "json"), True),
            ),
            (
                "`[p.grasps for p in fcgrasp.plan_many(files)]`",
                timed(lambda: [p.grasps for p in fcgrasp.plan_many(files)], repeat, False),
                "`fcgrasp.plan(f).grasps`",
                sums(lambda f: fcgrasp.plan(f).grasps, False),
            ),
        ]
        assert len(out.read_text().splitlines()) == n
        print("| run | wall | CPU | single runs | their wall, summed | / cores | batch wall ÷ that | batch CPU ÷ their CPU |")
        print("|---|---:|---:|---|---:|---:|---:|---:|")
        for name, (wall_b, cpu_b), single, (wall_s, cpu_s) in rows:
            print(
                f"| {name} | {wall_b:.0f} ms | {cpu_b:.0f} ms | {single} | {wall_s:.0f} ms | {wall_s / cores:.0f} ms "
                f"| {wall_b / (wall_s / cores):.2f} | {cpu_b / cpu_s:.2f} |"
            )
        planning = sum(fcgrasp.plan(f, threads=1).stats["elapsed_ms"] for f in files)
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
