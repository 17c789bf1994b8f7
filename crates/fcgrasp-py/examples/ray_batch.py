"""Plan many meshes (or polygons) across a Ray cluster: the lines of ``fcgrasp batch``.

Every node needs the package (``pip install crates/fcgrasp-py``, or a wheel built once with
``maturin build --release`` and installed on each node). Ray tasks each plan a chunk of
files with ``fcgrasp.plan_many(workers=1)``; the driver writes one JSON line per object as
the chunks come back, exactly as ``fcgrasp batch`` does::

    {"input": path, "result": {...} | null, "error": message | null}

and skips the inputs already in the output, so an interrupted run resumes. On one machine
``fcgrasp batch`` is simpler and as fast; this is for a cluster::

    ray start --head                    # on the head node; `ray start --address=HEAD:6379` on the others
    python crates/fcgrasp-py/examples/ray_batch.py meshes/ -o results.jsonl --address auto --top 5

Without ``--address`` it starts a local Ray with every core of this machine.
"""

import argparse
import json
import os
from typing import Dict, Iterable, List

import ray

# The files a folder contributes, as for `fcgrasp batch`.
EXTENSIONS = (".json", ".obj", ".stl", ".off", ".ply")


def collect_inputs(inputs: Iterable[str]) -> List[str]:
    """Files as given and the input files inside folders (any depth), without repeats."""
    seen, out = set(), []
    for given in inputs:
        if os.path.isdir(given):
            found = [
                os.path.join(root, name)
                for root, _, names in os.walk(given)
                for name in names
                if name.lower().endswith(EXTENSIONS)
            ]
            files = sorted(found)
        else:
            files = [given]
        for f in files:
            if f not in seen:
                seen.add(f)
                out.append(f)
    return out


@ray.remote(num_cpus=1)
def plan_chunk(paths: List[str], options: Dict) -> List[str]:
    """The batch lines of some files, planned on one core of a node."""
    import fcgrasp

    lines = []
    for path, result in zip(paths, fcgrasp.plan_many(paths, workers=1, **options)):
        failed = isinstance(result, BaseException)
        line = {
            "input": path,
            "result": None if failed else result.to_dict(),
            "error": str(result) if failed else None,
        }
        lines.append(json.dumps(line))
    return lines


def done_inputs(output: str) -> set:
    """The inputs already in the output (an incomplete last line is cut off)."""
    if not os.path.exists(output):
        return set()
    with open(output, "rb") as f:
        data = f.read()
    complete = data.rfind(b"\n") + 1
    if complete < len(data):
        with open(output, "r+b") as f:
            f.truncate(complete)
    return {json.loads(line)["input"] for line in data[:complete].decode().splitlines() if line.strip()}


def run(inputs: Iterable[str], output: str, chunk: int = 8, **options) -> Dict[str, int]:
    """Plans every input not yet in `output` on the current Ray cluster (``ray.init`` first),
    appending one line per object; returns the counts."""
    todo = collect_inputs(inputs)
    done = done_inputs(output)
    todo_now = [p for p in todo if p not in done]
    pending = [plan_chunk.remote(todo_now[i : i + chunk], options) for i in range(0, len(todo_now), chunk)]
    failed = 0
    with open(output, "a") as out:
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for line in ray.get(ready[0]):
                failed += json.loads(line)["error"] is not None
                out.write(line + "\n")
            out.flush()
    return {"inputs": len(todo), "planned": len(todo_now) - failed, "failed": failed, "skipped": len(todo) - len(todo_now)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("inputs", nargs="+", help="files and folders")
    parser.add_argument("-o", "--output", required=True, help="the JSON Lines file")
    parser.add_argument("--address", help="the Ray cluster (e.g. auto); default: a local Ray")
    parser.add_argument("--chunk", type=int, default=8, help="files per Ray task")
    parser.add_argument("--friction", type=float)
    parser.add_argument("--top", type=int, default=10)
    parser.add_argument("--kind", default="all")
    parser.add_argument("--rank", default="width")
    parser.add_argument("--allow-open", action="store_true")
    args = parser.parse_args()
    ray.init(address=args.address)
    options = {"top": args.top, "kind": args.kind, "rank": args.rank, "allow_open": args.allow_open}
    if args.friction is not None:
        options["friction"] = args.friction
    counts = run(args.inputs, args.output, chunk=args.chunk, **options)
    print("ray_batch: {inputs} inputs: {planned} planned, {failed} failed, {skipped} already in the output".format(**counts))
    return 1 if counts["failed"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
