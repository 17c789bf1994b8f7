"""The GIL is released while planning: another Python thread runs meanwhile."""

import threading
import time

import trimesh

import fcgrasp


def loops_while(thread: threading.Thread) -> int:
    n = 0
    while thread.is_alive():
        n += 1
    return n


def test_python_threads_run_while_a_plan_runs():
    sphere = trimesh.creation.icosphere(subdivisions=3)  # about 0.3–0.8 s with rank="epsilon"
    started = threading.Event()
    took = []

    def work():
        started.set()
        t = time.perf_counter()
        fcgrasp.plan(sphere, rank="epsilon", threads=1)
        took.append(time.perf_counter() - t)

    # The rate of the loop below on this machine, over a thread that only sleeps 20 ms.
    idle = threading.Thread(target=time.sleep, args=(0.02,))
    idle.start()
    per_20ms = loops_while(idle)

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    n = loops_while(worker)
    # Held GIL: the loop would run only until the worker enters the native call (one switch
    # interval, 5 ms). Released: all along the plan, here at least 100 ms.
    assert took[0] > 0.1, took
    assert n > 2 * per_20ms, (n, per_20ms, took)
