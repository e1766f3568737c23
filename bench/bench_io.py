"""Binary PLY read speed: recon_core.io.read_scan against numpy.fromfile and Open3D.

Writes 1 M and 5 M point binary little-endian PLYs (x y z nx ny nz float32, the
common scanner layout; plus a float64 variant at 1 M) to a temp dir, then times, in
the same process and interleaved per repeat (the machine is shared: interleaving
spreads the noise evenly), the median of ``REPEATS`` runs of:

- ``fromfile``: ``numpy.fromfile`` of the vertex bytes with the structured dtype,
  the baseline (ratio = fromfile time / method time; 1.0 = as fast as fromfile);
- ``write_floor``: no reading at all, only allocating the reader's outputs (two
  (N, 3) float64) and writing every byte once (``fill``): the best ratio any reader
  returning that contract can reach here;
- ``fromfile+astype``: fromfile then one ``astype(float64)`` of the (N, 6) block;
- ``read_scan``: ours (View with float64 points and normals, finite check), with the
  default ``ply_vertex.CONVERT_THREADS`` and with 1 thread; ``read_scan m->mm``
  with the unit scale;
- ``open3d``: ``open3d.io.read_point_cloud`` plus ``np.asarray`` of points/normals.

With ``--ideas`` (1 M points only) it also times other ways to get the bytes to the
same chunk loop (float32: the reader's structured cast; float64: aligned column
copies), one thread, each against the same loop reading the ``mmap`` (``idea mmap``):
``idea preadv``, the vertex block read chunk by chunk with ``os.preadv`` into one
reusable L2-sized buffer (no page faults on a map, an aligned source); ``idea
populate``, the map prefaulted by ``madvise(MADV_POPULATE_READ)``; ``idea
willneed``, ``madvise`` ``MADV_WILLNEED`` then ``MADV_SEQUENTIAL``.

With ``--compiled`` (1 M float32 only; needs ``cffi`` and a C compiler, bench only,
not a dependency of the package) it also times ``compiled 1 pass``: a C loop built at
run time (``-O3 -march=native``) that reads each record of the mapped file once and
writes both float64 trios and the finiteness sum, into fresh outputs like the reader's:
what a compiled de-interleave-and-cast kernel would reach here.

Each method is timed by wall clock (the bar) and by process CPU time (user + system
of all threads: what the method costs, nearly free of the preemption a loaded
machine adds to the wall clock). The machine load (load average, share of idle CPU
during the run) is recorded with the figures.

Run: ``.venv/bin/python bench/bench_io.py [--ideas] [--compiled]`` (``taskset -c 0,1`` to pin it);
writes ``bench/results/io.json``.
"""

from __future__ import annotations

import json
import mmap
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from recon_core.io import ply_vertex, read_scan  # noqa: E402

REPEATS = 9
BAR = 0.5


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


def cpu_ticks() -> tuple[int, int]:
    """(idle, total) jiffies of the whole machine from /proc/stat (0, 0 elsewhere)."""
    try:
        with open("/proc/stat") as f:
            vals = [int(x) for x in f.readline().split()[1:9]]
    except OSError:
        return 0, 0
    return vals[3] + vals[4], sum(vals)


def load() -> list[float]:
    return [round(x, 2) for x in os.getloadavg()]


def timed(fn) -> tuple[float, float]:
    c0, t0 = time.process_time(), time.perf_counter()
    out = fn()
    t1, c1 = time.perf_counter(), time.process_time()
    del out
    return t1 - t0, c1 - c0


def with_threads(k: int, fn):
    def run():
        saved = ply_vertex.CONVERT_THREADS
        ply_vertex.CONVERT_THREADS = k
        try:
            return fn()
        finally:
            ply_vertex.CONVERT_THREADS = saved

    return run


MADV_POPULATE_READ = 22  # Linux 5.14


def _cast_loop(n: int, rec: np.dtype, chunks) -> tuple[np.ndarray, np.ndarray]:
    """The reader's chunk loop (casts or aligned column copies, finiteness sums) over
    ``chunks``: an iterator of (start, end, (m,) record array)."""
    p, q = np.empty((n, 3)), np.empty((n, 3))
    f3 = np.dtype([(c, np.float64) for c in "xyz"])
    views = []
    for dst, names in ((p, ("x", "y", "z")), (q, ("nx", "ny", "nz"))):
        sdt = np.dtype(
            {
                "names": list(names),
                "formats": [rec.fields[c][0] for c in names],
                "offsets": [rec.fields[c][1] for c in names],
                "itemsize": rec.itemsize,
            }
        )
        views.append((dst, dst.view(f3).reshape(n), names, sdt))
    copy = rec.fields["x"][0] == np.float64
    total = 0.0
    for s, e, src in chunks:
        for dst, dview, names, sdt in views:
            if copy:
                for j, c in enumerate(names):
                    np.copyto(dst[s:e, j], src[c])
            else:
                np.copyto(dview[s:e], src.view(sdt), casting="unsafe")
            total += float(np.add.reduce(dst[s:e], axis=None))
    assert np.isfinite(total)
    return p, q


def idea_methods(path: Path, n: int, offset: int, rec: np.dtype) -> dict:
    """Other ways to get the vertex bytes to the same chunk loop (``--ideas``)."""
    step = ply_vertex._chunk_records(rec.itemsize)

    def from_map(*advice: int):
        def run():
            with open(path, "rb") as f:
                mm = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
            for a in advice:
                mm.madvise(a)
            stage = np.empty(step, dtype=rec)
            stage_u8 = stage.view(np.uint8)
            staged = rec.fields["x"][0] == np.float64

            def chunks(recs):
                for s in range(0, n, step):
                    e = min(s + step, n)
                    if staged:  # as the reader: float64 chunks go through an aligned copy
                        np.copyto(stage_u8[: (e - s) * rec.itemsize], recs[s:e].view(np.uint8))
                        yield s, e, stage[: e - s]
                    else:
                        yield s, e, recs[s:e]

            try:
                return _cast_loop(n, rec, chunks(np.ndarray((n,), rec, buffer=mm, offset=offset)))
            finally:
                mm.close()

        return run

    def preadv():
        fd = os.open(path, os.O_RDONLY)
        try:
            stage = np.empty(step, dtype=rec)
            mv = memoryview(stage.view(np.uint8))

            def chunks():
                for s in range(0, n, step):
                    e = min(s + step, n)
                    size = (e - s) * rec.itemsize
                    if os.preadv(fd, [mv[:size]], offset + s * rec.itemsize) != size:
                        raise OSError("short read")
                    yield s, e, stage[: e - s]

            return _cast_loop(n, rec, chunks())
        finally:
            os.close(fd)

    return {
        "idea mmap": from_map(),
        "idea preadv": preadv,
        "idea populate": from_map(MADV_POPULATE_READ),
        "idea willneed": from_map(mmap.MADV_WILLNEED, mmap.MADV_SEQUENTIAL),
    }


_C_KERNEL = r"""
#include <string.h>
double deint6(const unsigned char *src, long n, long stride, double *p, double *q) {
    double s = 0.0;
    for (long i = 0; i < n; i++, src += stride) {
        float v[6];
        memcpy(v, src, 24);
        p[3*i] = v[0]; p[3*i+1] = v[1]; p[3*i+2] = v[2];
        q[3*i] = v[3]; q[3*i+1] = v[4]; q[3*i+2] = v[5];
        s += (double)v[0] + v[1] + v[2] + v[3] + v[4] + v[5];
    }
    return s;
}
"""


def compiled_method(path: Path, n: int, offset: int, build_dir: str):
    """``compiled 1 pass`` (module docstring), or None without cffi or a compiler."""
    try:
        from cffi import FFI

        ffi = FFI()
        ffi.cdef("double deint6(const unsigned char *, long, long, double *, double *);")
        ffi.set_source("_bench_deint", _C_KERNEL, extra_compile_args=["-O3", "-march=native"])
        so = ffi.compile(tmpdir=build_dir)
        import importlib.util

        spec = importlib.util.spec_from_file_location("_bench_deint", so)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    except Exception as exc:  # noqa: BLE001 -- cffi, distutils and the compiler each raise their own; the idea is skipped, said so
        print(f"compiled kernel skipped: {exc}")
        return None
    lib, cffi_ = mod.lib, mod.ffi

    def run():
        m = np.memmap(path, dtype=np.uint8, mode="r")
        p, q = np.empty((n, 3)), np.empty((n, 3))
        total = lib.deint6(
            cffi_.from_buffer(m) + offset,
            n,
            24,
            cffi_.cast("double *", p.ctypes.data),
            cffi_.cast("double *", q.ctypes.data),
        )
        assert np.isfinite(total)
        return p, q

    return run


def bench_file(
    path: Path,
    n: int,
    offset: int,
    dtype: str,
    with_o3d: bool,
    ideas: bool = False,
    compiled: bool = False,
) -> dict:
    rec = np.dtype([(c, "<" + dtype) for c in ("x", "y", "z", "nx", "ny", "nz")])
    flat = np.dtype("<" + dtype)

    def fromfile():
        return np.fromfile(path, dtype=rec, count=n, offset=offset)

    def write_floor():
        p, q = np.empty((n, 3)), np.empty((n, 3))
        p.fill(1.0)
        q.fill(1.0)
        return p, q

    def fromfile_astype():
        a = np.fromfile(path, dtype=flat, count=n * 6, offset=offset).reshape(n, 6)
        return a.astype(np.float64)

    def ours(unit=None):
        def run():
            (v,) = read_scan(path, unit=unit)
            assert len(v) == n and v.normals is not None
            return v

        return run

    methods = {
        "fromfile": fromfile,
        "write_floor": write_floor,
        "fromfile+astype": fromfile_astype,
        "read_scan": ours(),
        "read_scan 1 thread": with_threads(1, ours()),
    }
    if n == 1_000_000 and dtype == "f4":
        methods["read_scan m->mm"] = ours("m")
    if with_o3d:
        import open3d as o3d

        def o3d_read():
            pc = o3d.io.read_point_cloud(str(path))
            return np.asarray(pc.points), np.asarray(pc.normals)

        methods["open3d"] = o3d_read
    if ideas and n == 1_000_000:
        methods.update(idea_methods(path, n, offset, rec))
    if compiled and n == 1_000_000 and dtype == "f4":
        fn = compiled_method(path, n, offset, str(path.parent))
        if fn is not None:
            ref = fromfile()
            p, q = fn()
            assert np.array_equal(p[:, 0], ref["x"]) and np.array_equal(q[:, 2], ref["nz"])
            methods["compiled 1 pass"] = fn
    for fn in methods.values():  # warm the page cache and the allocator
        timed(fn)
    wall: dict[str, list[float]] = {k: [] for k in methods}
    cpu: dict[str, list[float]] = {k: [] for k in methods}
    load0, ticks0 = load(), cpu_ticks()
    for _ in range(REPEATS):
        for k, fn in methods.items():
            w, c = timed(fn)
            wall[k].append(w)
            cpu[k].append(c)
    ticks1 = cpu_ticks()
    idle = (ticks1[0] - ticks0[0]) / max(ticks1[1] - ticks0[1], 1)
    med = {k: statistics.median(v) for k, v in wall.items()}
    cmed = {k: statistics.median(v) for k, v in cpu.items()}
    return {
        "n_points": n,
        "dtype": dtype,
        "file_mb": round(path.stat().st_size / 1e6, 1),
        "load_before": load0,
        "load_after": load(),
        "idle_share_during": round(idle, 3),
        "median_ms": {k: round(v * 1e3, 2) for k, v in med.items()},
        "min_ms": {k: round(min(v) * 1e3, 2) for k, v in wall.items()},
        "cpu_median_ms": {k: round(v * 1e3, 2) for k, v in cmed.items()},
        "all_ms": {k: [round(x * 1e3, 2) for x in v] for k, v in wall.items()},
        "ratio_to_fromfile": {k: round(med["fromfile"] / v, 3) for k, v in med.items()},
        "cpu_ratio_to_fromfile": {k: round(cmed["fromfile"] / v, 3) for k, v in cmed.items()},
    }


def main() -> None:
    ideas = "--ideas" in sys.argv[1:]
    compiled = "--compiled" in sys.argv[1:]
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
            results.append(bench_file(path, n, offset, dtype, with_o3d, ideas, compiled))
            path.unlink()
    print(
        f"{'points':>9} {'type':>4} {'method':>18} {'median ms':>10} {'vs fromfile':>12}"
        f" {'cpu ms':>8} {'cpu ratio':>10}"
    )
    for r in results:
        for k, ms in r["median_ms"].items():
            print(
                f"{r['n_points']:>9} {r['dtype']:>4} {k:>18} {ms:>10.2f} "
                f"{r['ratio_to_fromfile'][k]:>12.3f} {r['cpu_median_ms'][k]:>8.2f} "
                f"{r['cpu_ratio_to_fromfile'][k]:>10.3f}"
            )
        print(
            f"{'':>9} {'':>4} load {r['load_before']} -> {r['load_after']}, "
            f"idle CPU share during the run {r['idle_share_during']:.0%}"
        )
    one_m = next(r for r in results if r["n_points"] == 1_000_000 and r["dtype"] == "f4")
    ratio = one_m["ratio_to_fromfile"]["read_scan"]
    bar_met = ratio >= BAR
    print(
        f"bar (read_scan >= {BAR} x fromfile at 1 M float32 points): "
        f"{'met' if bar_met else 'NOT met'} ({ratio:.3f}; write floor "
        f"{one_m['ratio_to_fromfile']['write_floor']:.3f})"
    )
    out = {
        "bench": "io",
        "date": time.strftime("%Y-%m-%d %H:%M:%S"),
        "machine": {
            "platform": platform.platform(),
            "python": platform.python_version(),
            "numpy": np.__version__,
            "cpus": os.cpu_count(),
            "affinity": sorted(os.sched_getaffinity(0))
            if hasattr(os, "sched_getaffinity")
            else None,
        },
        "repeats": REPEATS,
        "convert_threads": ply_vertex.CONVERT_THREADS,
        "chunk_records": ply_vertex.CHUNK_RECORDS,
        "bar": f"read_scan ratio_to_fromfile >= {BAR} at 1 M points",
        "bar_met": bar_met,
        "results": results,
    }
    dest = REPO / "bench" / "results"
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "io.json").write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
