"""fcgrasp.plan_many: input order, isolated errors, workers, tqdm-compatible progress."""

import io
from pathlib import Path

import pytest
import shapely.geometry as sg
import tqdm
import trimesh

import fcgrasp
from conftest import DATA, data_files, untimed


def objects(tmp: Path):
    bad = tmp / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n")
    return [
        *data_files(),
        trimesh.creation.box(extents=(1, 2, 3)),
        sg.Polygon([(0, 0), (3, 0), (3, 1), (0, 1)]),
        tmp / "missing.json",
        bad,
        42,
        ([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]),  # an open sheet
        str(DATA / "square.json"),
    ]


def same(a, b) -> bool:
    if isinstance(a, BaseException) or isinstance(b, BaseException):
        return type(a) is type(b) and str(a) == str(b)
    return untimed(a.to_dict()) == untimed(b.to_dict())


def serial(objs, **options):
    out = []
    for obj in objs:
        try:
            out.append(fcgrasp.plan(obj, **options))
        except Exception as e:
            out.append(e)
    return out


@pytest.mark.parametrize("workers", [None, 1, 2])
def test_results_in_input_order_equal_serial_plans(tmp: Path, workers):
    objs = objects(tmp)
    many = fcgrasp.plan_many(objs, workers=workers, top=4)
    expected = serial(objs, top=4)
    assert len(many) == len(objs)
    assert all(same(a, b) for a, b in zip(many, expected))
    kinds = [type(r).__name__ for r in many[-6:]]
    assert kinds == ["Plan", "FileNotFoundError", "ValueError", "TypeError", "ValueError", "Plan"]
    assert str(many[-3]).startswith("cannot plan a int")
    assert "has no neighbour" in str(many[-2])


def test_options_apply_to_every_object_and_are_checked_first():
    objs = [DATA / "l_plate.obj", DATA / "plate_hole.json"]
    for r, path in zip(fcgrasp.plan_many(objs, kind="squeeze", top=2), objs):
        assert untimed(r.to_dict()) == untimed(fcgrasp.plan(path, kind="squeeze", top=2).to_dict())
    with pytest.raises(ValueError, match="friction coefficient -1 must be finite"):
        fcgrasp.plan_many(objs, friction=-1)
    with pytest.raises(ValueError, match="workers=0"):
        fcgrasp.plan_many(objs, workers=0)


def test_progress_tqdm_bar_class_true_and_callable(tmp: Path):
    objs = objects(tmp)
    with tqdm.tqdm(total=len(objs), file=io.StringIO()) as bar:
        fcgrasp.plan_many(objs, progress=bar)
        assert bar.n == len(objs)
    ticks = []
    fcgrasp.plan_many(objs, progress=ticks.append)
    assert ticks == [1] + [1] * (len(objs) - 1)  # first the unconvertible 42
    made = []

    class Bar:
        def __init__(self, total):
            self.total, self.n, self.closed = total, 0, False
            made.append(self)

        def update(self, n):
            self.n += n

        def close(self):
            self.closed = True

    fcgrasp.plan_many(objs, progress=Bar)
    assert (made[0].total, made[0].n, made[0].closed) == (len(objs), len(objs), True)
    assert len(fcgrasp.plan_many(objs[:2], progress=True)) == 2
    with pytest.raises(TypeError, match="progress"):
        fcgrasp.plan_many(objs, progress=3)


def test_an_error_in_the_progress_callback_stops_the_run():
    def boom(n):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        fcgrasp.plan_many([DATA / "square.json"] * 20, progress=boom, workers=1)


def test_generators_and_empty_inputs():
    assert fcgrasp.plan_many(iter([])) == []
    assert len(fcgrasp.plan_many(p for p in [DATA / "square.json"])) == 1
