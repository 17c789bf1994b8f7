"""The Ray recipe (examples/ray_batch.py) on a local Ray of two CPUs gives the lines of the
serial `fcgrasp batch` on a small folder of meshes."""

import importlib.util
import json
import shutil
from pathlib import Path

import pytest
import trimesh

from conftest import DATA, GEOMVIEW, run_cli, untimed

try:
    import ray
except ImportError:  # never skipped: the recipe must be tested
    pytest.fail("Ray is not installed: pip install ray (scripts/test installs it)", pytrace=False)

RECIPE = Path(__file__).resolve().parents[1] / "examples" / "ray_batch.py"


def load_recipe():
    spec = importlib.util.spec_from_file_location("ray_batch", RECIPE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def lines(path: Path) -> dict:
    out = {}
    for line in path.read_text().splitlines():
        v = json.loads(line)
        if v["result"] is not None:
            v["result"] = untimed(v["result"])
        out[v["input"]] = v
    return out


def mesh_folder(root: Path) -> Path:
    folder = root / "meshes"
    (folder / "sub").mkdir(parents=True)
    for name in ("c_prism.obj", "l_plate.obj"):
        shutil.copy(DATA / name, folder / name)
    for name in ("cube.off", "dodec.off", "tref.off", "icosa.off"):
        shutil.copy(GEOMVIEW / name, folder / "sub" / name)
    trimesh.creation.box(extents=(1, 2, 3)).export(folder / "box.stl")
    trimesh.creation.cylinder(radius=1, height=2, sections=12).export(folder / "cylinder.ply")
    trimesh.creation.icosphere(subdivisions=1).export(folder / "sub" / "ball.obj")
    (folder / "broken.off").write_text("OFF\n3 1 0\n0 0 0\n")
    return folder


def test_ray_recipe_equals_the_serial_batch(tmp_path: Path):
    folder = mesh_folder(tmp_path)
    serial = tmp_path / "serial.jsonl"
    out = run_cli("batch", folder, "-o", serial, "--top", "4", "--threads", "1")
    assert out.returncode == 1, out.stderr.decode()  # broken.off and the open tref.off fail
    recipe = load_recipe()
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        distributed = tmp_path / "ray.jsonl"
        counts = recipe.run([str(folder)], str(distributed), chunk=3, top=4)
        assert counts == {"inputs": 10, "planned": 8, "failed": 2, "skipped": 0}
        assert lines(distributed) == lines(serial)
        # Resumable: a second run has nothing left to do.
        again = recipe.run([str(folder)], str(distributed), chunk=3, top=4)
        assert again["skipped"] == 10 and len(distributed.read_text().splitlines()) == 10
    finally:
        ray.shutdown()
