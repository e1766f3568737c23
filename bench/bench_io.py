"""Binary PLY read speed: recon_core.io.read_scan against numpy.fromfile and Open3D.

Writes 1 M and 5 M point binary little-endian PLYs (x y z nx ny nz float32, the
common scanner layout; plus a float64 variant at 1 M) to a temp dir, then times, in
the same process and interleaved per repeat (the machine is shared: interleaving
spreads the noise evenly), the median of 5 runs of:

- ``fromfile``: ``numpy.fromfile`` of the vertex bytes with the structured dtype,
  the baseline (ratio = fromfile time / method time; 1.0 = as fast as fromfile);
- ``fromfile+astype``: fromfile then one ``astype(float64)`` of the (N, 6) block,
  the floor for any reader that must return float64;
- ``read_scan``: ours (View with float64 points and normals, finite check);
- ``open3d``: ``open3d.io.read_point_cloud`` plus ``np.asarray`` of points/normals.

Run: ``.venv/bin/python bench/bench_io.py``; writes ``bench/results/io.json``.
"""

from __future__ import annotations

import json
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from recon_core.io import read_scan  # noqa: E402

REPEATS = 5


def write_ply(path: Path, n: int, dtype: str, seed: int = 0) -> int:
    rng = np.random.default_rng(seed)
    names = ("x", "y", "z", "nx", "ny", "nz")
    rec = np.empty(n, dtype=[(c, "<" + dtype) for c in names])
    pts = rng.normal(size=(n, 3)) * 5000.0
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    for j, c in enumerate(names):
        rec[c] = (pts if j < 3 else nrm)[:, j % 3]
    ply_type = {"f4": "float", "f8": "double"}[dtype]
    head = f"ply\nformat binary_little_endian 1.0\nelement vertex {n}\n"
    head += "".join(f"property {ply_type} {c}\n" for c in names) + "end_header\n"
    with open(path, "wb") as f:
        f.write(head.encode())
        rec.tofile(f)
    return len(head)


def timed(fn) -> float:
    t0 = time.perf_counter()
    out = fn()
    dt = time.perf_counter() - t0
    del out
    return dt


def bench_file(path: Path, n: int, offset: int, dtype: str, with_o3d: bool) -> dict:
    rec = np.dtype([(c, "<" + dtype) for c in ("x", "y", "z", "nx", "ny", "nz")])
    flat = np.dtype("<" + dtype)

    def fromfile():
        return np.fromfile(path, dtype=rec, count=n, offset=offset)

    def fromfile_astype():
        a = np.fromfile(path, dtype=flat, count=n * 6, offset=offset).reshape(n, 6)
        return a.astype(np.float64)

    def ours():
        (v,) = read_scan(path)
        assert len(v) == n and v.normals is not None
        return v

    methods = {"fromfile": fromfile, "fromfile+astype": fromfile_astype, "read_scan": ours}
    if with_o3d:
        import open3d as o3d

        def o3d_read():
            pc = o3d.io.read_point_cloud(str(path))
            return np.asarray(pc.points), np.asarray(pc.normals)

        methods["open3d"] = o3d_read
    for fn in methods.values():  # warm the page cache and the allocator
        timed(fn)
    times: dict[str, list[float]] = {k: [] for k in methods}
    for _ in range(REPEATS):
        for k, fn in methods.items():
            times[k].append(timed(fn))
    med = {k: statistics.median(v) for k, v in times.items()}
    base = med["fromfile"]
    return {
        "n_points": n,
        "dtype": dtype,
        "file_mb": round(path.stat().st_size / 1e6, 1),
        "median_ms": {k: round(v * 1e3, 2) for k, v in med.items()},
        "all_ms": {k: [round(x * 1e3, 2) for x in v] for k, v in times.items()},
        "ratio_to_fromfile": {k: round(base / v, 3) for k, v in med.items()},
        "ratio_to_astype_floor": round(med["fromfile+astype"] / med["read_scan"], 3),
    }


def main() -> None:
    try:
        import open3d  # noqa: F401

        with_o3d = True
    except ImportError:
        with_o3d = False
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for n, dtype in ((1_000_000, "f4"), (5_000_000, "f4"), (1_000_000, "f8")):
            path = Path(tmp) / f"bench_{n}_{dtype}.ply"
            offset = write_ply(path, n, dtype)
            results.append(bench_file(path, n, offset, dtype, with_o3d))
            path.unlink()
    print(f"{'points':>9} {'type':>4} {'method':>16} {'median ms':>10} {'vs fromfile':>12}")
    for r in results:
        for k, ms in r["median_ms"].items():
            print(
                f"{r['n_points']:>9} {r['dtype']:>4} {k:>16} {ms:>10.2f} {r['ratio_to_fromfile'][k]:>12.3f}"
            )
        print(
            f"{'':>9} {'':>4} {'read_scan / floor':>16} {'':>10} {r['ratio_to_astype_floor']:>12.3f}"
        )
    one_m = next(r for r in results if r["n_points"] == 1_000_000 and r["dtype"] == "f4")
    bar_met = one_m["ratio_to_fromfile"]["read_scan"] >= 0.5
    print(
        f"bar (read_scan >= 0.5 x fromfile at 1 M float32 points): {'met' if bar_met else 'NOT met'}"
    )
    out = {
        "bench": "io",
        "date": time.strftime("%Y-%m-%d %H:%M:%S"),
        "machine": {
            "platform": platform.platform(),
            "python": platform.python_version(),
            "numpy": np.__version__,
        },
        "repeats": REPEATS,
        "bar": "read_scan ratio_to_fromfile >= 0.5 at 1 M points",
        "bar_met": bar_met,
        "results": results,
    }
    dest = REPO / "bench" / "results"
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "io.json").write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
