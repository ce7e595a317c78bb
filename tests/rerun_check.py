"""Reads a droplet Rerun recording with the rerun-sdk Python package and checks it against
what the run says it logged.

Usage: python3 tests/rerun_check.py RUN.rrd EXPECTED.json

EXPECTED.json (written by tests/rerun_recording.rs from the run's timeseries.csv and
summary.json): particles, steps, times, surface_counts, r_x (one entry per sample) and
entities. Exits 0 when the recording matches, else 1 with the first mismatch; 3 when
rerun-sdk (with its datafusion extra) is missing or of another version than the crate.
"""

import json
import math
import sys

SDK_VERSION = "0.36."
INSTALL = "python3 -m pip install 'rerun-sdk[datafusion]==0.36.3'"

try:
    import pyarrow as pa
    import rerun as rr
    import datafusion  # noqa: F401  (the dataset reader returns DataFusion frames)
except ImportError as e:
    print(f"rerun_check: {e}; install the reader with: {INSTALL}", file=sys.stderr)
    sys.exit(3)

if not rr.__version__.startswith(SDK_VERSION):
    print(f"rerun_check: rerun-sdk {rr.__version__} is not {SDK_VERSION}x; {INSTALL}", file=sys.stderr)
    sys.exit(3)


def fail(message):
    print(f"rerun_check: {message}", file=sys.stderr)
    sys.exit(1)


def lengths(table, column):
    """Number of instances per row of a component column (None where nothing was logged)."""
    return [None if v is None else len(v) for v in table.column(column).to_pylist()]


def main(rrd, expected_path):
    with open(expected_path) as f:
        want = json.load(f)
    frames = len(want["steps"])
    # A local server on the loopback holds the file as a one-segment dataset.
    with rr.server.Server(host="127.0.0.1", datasets={"run": [rrd]}) as server:
        dataset = server.client().get_dataset("run")
        # Row order is the reader's: put the frames in step order.
        table = dataset.reader(index="step").to_arrow_table().sort_by("step")
        static = dataset.reader(index=None).to_arrow_table()

    entities = set()
    for field in list(table.schema) + list(static.schema):
        path = (field.metadata or {}).get(b"rerun:entity_path")
        if path is not None and not path.decode().startswith("/__"):
            entities.add(path.decode())
    if entities != set(want["entities"]):
        fail(f"entity paths {sorted(entities)}, expected {sorted(want['entities'])}")

    steps = table.column("step").to_pylist()
    if steps != [int(s) for s in want["steps"]]:
        fail(f"{len(steps)} frames at steps {steps}, expected {frames} at {want['steps']}")
    # sim_time is a duration timeline in nanoseconds (timedelta would cut it to microseconds).
    times = [ns / 1e9 for ns in table.column("sim_time").cast(pa.int64()).to_pylist()]
    for got, t in zip(times, want["times"]):
        if abs(got - t) > 1e-9:
            fail(f"sim_time {got} s where the run sampled {t} s")

    n = want["particles"]
    counts = {
        "/droplet/particles:Points2D:positions": [n] * frames,
        "/droplet/normals:Arrows2D:vectors": [int(c) for c in want["surface_counts"]],
        "/droplet/normals:Arrows2D:origins": [int(c) for c in want["surface_counts"]],
        # One closed line per drop: its first surface particle again at its end.
        "/droplet/outline:LineStrips2D:strips": [int(d) for d in want["drops"]],
    }
    for column, expected in counts.items():
        got = lengths(table, column)
        if got != expected:
            fail(f"{column}: {got} instances per frame, expected {expected}")
    strips = table.column("/droplet/outline:LineStrips2D:strips").to_pylist()
    points = [sum(len(s) for s in frame) for frame in strips]
    closed = [int(c) + int(d) for c, d in zip(want["surface_counts"], want["drops"])]
    if points != closed:
        fail(f"outline points per frame {points}, expected {closed}")
    if any(s[0] != s[-1] for frame in strips for s in frame):
        fail("an outline is not closed")

    scalars = {
        "surface_count": want["surface_counts"],
        "r_x": want["r_x"],
    }
    for name, expected in scalars.items():
        got = [v[0] for v in table.column(f"/series/{name}:Scalars:scalars").to_pylist()]
        if not all(math.isclose(g, e, rel_tol=1e-12) for g, e in zip(got, expected)) or len(got) != frames:
            fail(f"series/{name} {got}, expected {expected}")

    scene = static.column("/scene:TextDocument:text").to_pylist()[0][0]
    summary = json.loads(static.column("/summary:TextDocument:text").to_pylist()[0][0])
    if "geometry:" not in scene or summary["particles"] != n:
        fail("the scene or summary text documents do not describe this run")
    print(f"rerun_check: {rrd}: {frames} frames of {n} points, entities {sorted(entities)}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail("usage: rerun_check.py RUN.rrd EXPECTED.json")
    main(sys.argv[1], sys.argv[2])
