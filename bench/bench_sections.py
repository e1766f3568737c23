"""Sections and segmentation: our vectorised cutters against a naive baseline, and the
propeller stages' wall time.

    .venv/bin/python bench/bench_sections.py [--repeats 3]

1. Planar cuts, 40 stations of a fine Wigley mesh (2001 x 301 grid, 2.4 M triangles):
   ``plane_sections`` (one signed-distance pass shared by all planes, only the
   triangles whose distance range spans each plane are cut) against the naive form that
   cuts every triangle for every plane (same chaining). Medians of the repeats, run
   alternately in one process; ratio naive / ours.
2. Chaining: our numpy graph + walk against a dict-of-lists walk over the same segments
   (the 40 stations' segments).
3. Cylindrical cuts of the VP1304 mesh refined to ~1 M triangles (Open3D midpoint
   subdivision), 35 radii: the blade-table load.
4. ``segment_propeller`` on 6 simulated VP1304 scans (600 k points, with normals), and
   ``blade_table`` (7 radii x 5 offsets) on the refined mesh.

Results: bench/results/sections.json.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from datetime import UTC, datetime
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
RESULTS = REPO / "bench" / "results"
PFF = REPO / ".." / "shared" / "data" / "propeller_pptc_vp1304" / "case2_PPTC.PFF"


def naive_plane_sections(mesh, normal, offsets):
    """Every triangle cut for every plane: the straightforward vectorised form."""
    from recon_core.sections.chain import chain_segments, crossed_edges, polylines_from_chains
    from recon_core.sections.planar import merge_tolerance

    V, F = mesh.vertices, mesh.triangles
    n = np.asarray(normal, dtype=float) / np.linalg.norm(normal)
    out = []
    for off in offsets:
        d = V @ n - off
        edges, segs = crossed_edges(F, d >= 0.0, V.shape[0])
        da, db = d[edges[:, 0]], d[edges[:, 1]]
        pts = V[edges[:, 0]] + (da / (da - db))[:, None] * (V[edges[:, 1]] - V[edges[:, 0]])
        out.append(polylines_from_chains(pts, chain_segments(segs, edges.shape[0]), merge_tolerance(V)))
    return out


def dict_chain(segments):
    """Baseline chaining: adjacency as a dict of lists, walked node by node."""
    adj: dict[int, list[int]] = {}
    for a, b in segments.tolist():
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    seen, chains = set(), []
    starts = [k for k, v in adj.items() if len(v) == 1] + list(adj)
    for s in starts:
        if s in seen:
            continue
        path, prev, cur = [s], None, s
        seen.add(s)
        while True:
            nxt = [v for v in adj[cur] if v != prev and v not in seen]
            if not nxt:
                break
            prev, cur = cur, nxt[0]
            seen.add(cur)
            path.append(cur)
        chains.append(path)
    return chains


def timed(fn, repeats):
    out = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    import open3d as o3d

    from recon_core.filtering.normals import estimate_normals
    from recon_core.sections import blade_table, cylindrical_sections, plane_sections
    from recon_core.sections.chain import chain_segments, crossed_edges
    from recon_core.segmentation import segment_propeller
    from recon_core.synthetic import (
        propeller_mesh,
        propeller_scan_setup,
        simulate_scans,
        vp1304_design,
        wigley_hull_mesh,
    )
    from recon_core.types import Mesh, transform_normals, transform_points

    rows, rec = [], {}
    hull = Mesh(*wigley_hull_mesh(n_x=2001, n_z=301))
    xs = np.linspace(-1900.0, 1900.0, 40) + 0.37
    ours, naive = [], []
    for _ in range(args.repeats):  # alternate the two
        ours += timed(lambda: plane_sections(hull, (1, 0, 0), xs), 1)
        naive += timed(lambda: naive_plane_sections(hull, (1, 0, 0), xs), 1)
    rec["planar"] = {"triangles": hull.n_triangles, "planes": len(xs), "ours_s": ours, "naive_s": naive}
    rows.append(("40 stations, 2.4 M triangles", statistics.median(ours), statistics.median(naive)))

    h = hull.vertices[:, 0]
    segs_all = []
    for x in xs[:10]:
        cand = hull.triangles[(h[hull.triangles].min(1) < x) & (h[hull.triangles].max(1) >= x)]
        _, segs = crossed_edges(cand, h - x >= 0, hull.n_vertices)
        segs_all.append(segs + (0 if not segs_all else max(s.max() for s in segs_all) + 1))
    segs = np.concatenate(segs_all)
    n_nodes = int(segs.max()) + 1
    a = timed(lambda: chain_segments(segs, n_nodes), args.repeats)
    b = timed(lambda: dict_chain(segs), args.repeats)
    rec["chaining"] = {"segments": int(segs.shape[0]), "ours_s": a, "dict_s": b}
    rows.append((f"chaining {segs.shape[0]} segments", statistics.median(a), statistics.median(b)))

    d = vp1304_design(PFF)
    m = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(propeller_mesh(d)[0]),
                                  o3d.utility.Vector3iVector(propeller_mesh(d)[1]))
    m = m.subdivide_midpoint(2)
    prop = Mesh(np.asarray(m.vertices), np.asarray(m.triangles, dtype=np.int64))
    radii = np.linspace(0.35, 0.96, 35) * d.radius_mm
    c = timed(lambda: cylindrical_sections(prop, radii), args.repeats)
    rec["cylindrical"] = {"triangles": prop.n_triangles, "radii": len(radii), "ours_s": c}
    rows.append((f"35 cylinders, {prop.n_triangles / 1e6:.1f} M triangles", statistics.median(c), float("nan")))

    V, F, S = propeller_scan_setup(d, n_views=6, seed=0)
    scans = simulate_scans(V, F, S, points_per_view=100_000, seed=0, random_frames=False)
    P = np.concatenate([transform_points(s.T_world_view, s.view.points) for s in scans])
    N = np.concatenate([transform_normals(s.T_world_view, estimate_normals(s.view.points, 20, np.zeros(3)))
                        for s in scans])
    g = timed(lambda: segment_propeller(P, N), args.repeats)
    rec["segment_propeller"] = {"points": int(P.shape[0]), "s": g}
    rows.append((f"segment_propeller, {P.shape[0] / 1e3:.0f} k points", statistics.median(g), float("nan")))
    xr = [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95]
    t = timed(lambda: blade_table(prop, np.eye(4), 5, d.radius_mm, xr), args.repeats)
    rec["blade_table"] = {"triangles": prop.n_triangles, "radii": len(xr) * 5, "s": t}
    rows.append(("blade_table, 7 x 5 radii", statistics.median(t), float("nan")))

    print(f"{'case':44s} {'ours (s)':>10s} {'baseline (s)':>13s} {'ratio':>7s}")
    for name, o, base in rows:
        ratio = base / o if np.isfinite(base) else float("nan")
        print(f"{name:44s} {o:10.3f} {base:13.3f} {ratio:7.1f}")
    RESULTS.mkdir(parents=True, exist_ok=True)
    out = {"date": datetime.now(UTC).isoformat(), "machine": platform.platform(),
           "python": platform.python_version(), "repeats": args.repeats, "results": rec}
    (RESULTS / "sections.json").write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
