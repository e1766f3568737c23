"""3-D propeller geometry from a :class:`PropellerDesign`: blade sections and the mesh.

Propeller frame (PFF "PCS"): x along the shaft, pointing downstream; the hub centred
at the origin; blade 0's reference line at zero skew along +y; a point at radius r and
angle theta is ``(x, r cos theta, r sin theta)``. Millimetres.

Construction of one cylindrical section at radius r (the classic lofting procedure,
e.g. Carlton, *Marine Propellers and Propulsion*, ch. 3; the PFF convention):

1. expanded section: chordwise coordinate xi, measured along the nose–tail line from the
   blade reference line, positive towards the leading edge; the leading edge at
   ``xi = le_offset`` (mid-chord reference when the design gives none), a station s
   (chord fraction from the leading edge) at ``xi = le_offset - s * chord``; offsets y
   normal to the nose–tail line, suction side positive;
2. pitch angle ``phi = atan(P / (2 pi r))``; in the unwrapped cylinder (c along the
   direction of rotation, x axial) the nose–tail line points to the leading edge along
   ``t = (cos phi, -sin phi)`` (the leading edge is upstream) and the suction side lies
   along ``n = (-sin phi, -cos phi)``: ``(c, x) = xi t + y n``;
3. wrap onto the cylinder: ``theta = theta_ref - h c / r`` with h = +1 for a right-handed
   propeller (clockwise seen from aft, i.e. rotation towards -theta), and
   ``theta_ref = h * skew`` (skew positive against the rotation); ``x += rake``.

Every point of a section therefore lies exactly on the cylinder of radius r, and the
nose–tail line is a helix of pitch P. Between the design radii all distributions,
including the resampled offsets, are interpolated by PCHIP in r/R (shape preserving, no
overshoot where the chord falls steeply near the tip).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import PchipInterpolator

from ..errors import ParameterError
from .meshes import compact, drop_degenerate, triangle_normals
from .propeller import PropellerDesign, section_offsets


def chord_grid(n_chord: int) -> np.ndarray:
    """(K,) cosine-spaced chord parameter in [0, 1], dense at both edges."""
    k = np.arange(n_chord)
    return 0.5 * (1.0 - np.cos(np.pi * k / (n_chord - 1)))


def _offset_table(design: PropellerDesign, n_chord: int):
    """Stations and offsets of every design radius on a common (n, K) chord grid."""
    u = chord_grid(n_chord)
    n = design.r_over_R.shape[0]
    if design.section_offsets is None:
        s = np.broadcast_to(u, (n, n_chord)).copy()
        ys, yp = section_offsets(
            u[None, :], design.chord_mm[:, None], design.max_thickness_mm[:, None],
            design.max_camber_mm[:, None],
        )
        return s, ys, yp
    # Resample the PFF offsets in w = sqrt((s - s0) / span): near a round nose the
    # offsets vary like sqrt(s - s0), i.e. linearly in w.
    w_out = np.sin(0.5 * np.pi * np.arange(n_chord) / (n_chord - 1))
    s_all, ys_all, yp_all = (np.empty((n, n_chord)) for _ in range(3))
    for i, (st, suc, pre) in enumerate(design.section_offsets):  # one loop per radius
        span = st[-1] - st[0]
        w = np.sqrt(np.clip((st - st[0]) / span, 0.0, 1.0))
        s_all[i] = st[0] + span * w_out**2
        ys_all[i] = PchipInterpolator(w, suc)(w_out)
        yp_all[i] = PchipInterpolator(w, pre)(w_out)
    return s_all, ys_all, yp_all


def _interp_design(design: PropellerDesign, x: np.ndarray, n_chord: int) -> dict:
    """Distributions at radii x (M,); below the first design radius the root section is
    continued unchanged at constant pitch angle (the part sunk into the hub)."""
    xr = design.r_over_R
    xc = np.clip(x, xr[0], 1.0)

    def radial(values: np.ndarray) -> np.ndarray:
        return PchipInterpolator(xr, values, axis=0)(xc)

    le = design.le_offset_mm if design.le_offset_mm is not None else 0.5 * design.chord_mm
    s_tab, ys_tab, yp_tab = _offset_table(design, n_chord)
    pitch = radial(design.pitch_mm) * np.where(x < xr[0], x / xr[0], 1.0)
    return {
        "r": x * design.radius_mm,
        "chord": radial(design.chord_mm),
        "pitch": pitch,
        "skew": np.radians(radial(design.skew_deg)),
        "rake": radial(design.rake_mm),
        "le": radial(le),
        "s": radial(s_tab),
        "ys": radial(ys_tab),
        "yp": radial(yp_tab),
    }


def _wrap(d: dict, y: np.ndarray, right_handed: bool) -> np.ndarray:
    """(M, K, 3) points of offsets y (M, K) wrapped onto the cylinders (steps 1-3)."""
    r = d["r"][:, None]
    phi = np.arctan2(d["pitch"][:, None], 2.0 * np.pi * r)
    xi = d["le"][:, None] - d["s"] * d["chord"][:, None]
    c = xi * np.cos(phi) - y * np.sin(phi)
    xa = -xi * np.sin(phi) - y * np.cos(phi) + d["rake"][:, None]
    h = 1.0 if right_handed else -1.0
    theta = h * d["skew"][:, None] - h * c / r
    return np.stack([xa, r * np.cos(theta), r * np.sin(theta)], axis=-1)


def blade_sections(
    design: PropellerDesign, r_over_R: np.ndarray, n_chord: int = 60
) -> tuple[np.ndarray, np.ndarray]:
    """Suction and pressure sides (M, K, 3) of blade 0 at radii r/R (M,), leading edge
    first (k = 0) to trailing edge (k = K - 1); radii below the first design radius give
    the root section continued into the hub."""
    if int(n_chord) < 4:
        raise ParameterError(f"n_chord must be >= 4, got {n_chord}")
    x = np.asarray(r_over_R, dtype=np.float64).reshape(-1)
    if not np.isfinite(x).all() or (x <= 0).any() or (x > 1.0 + 1e-12).any():
        raise ParameterError(f"r_over_R must lie in (0, 1], got {x}")
    d = _interp_design(design, np.minimum(x, 1.0), int(n_chord))
    return _wrap(d, d["ys"], design.right_handed), _wrap(d, d["yp"], design.right_handed)


def blade_section_3d(
    design: PropellerDesign, r_over_R: float, n_chord: int = 60
) -> tuple[np.ndarray, np.ndarray]:
    """Ground-truth section of blade 0 at r/R: (suction (K, 3), pressure (K, 3)) mm.

    Points run from the leading edge to the trailing edge on the cosine chord grid of
    :func:`propeller_mesh` (same ``n_chord``); all lie on the cylinder of radius
    ``r_over_R * D / 2``. At a design radius the mesh contains exactly these points.
    """
    x = float(r_over_R)
    if not design.r_over_R[0] - 1e-12 <= x <= 1.0 + 1e-12:
        raise ParameterError(
            f"r_over_R {x} is outside the blade, [{design.r_over_R[0]}, 1.0]"
        )
    suc, pre = blade_sections(design, np.array([min(max(x, design.r_over_R[0]), 1.0)]), n_chord)
    return suc[0], pre[0]


def _quads(ids_a: np.ndarray, ids_b: np.ndarray) -> np.ndarray:
    """Triangles of the strip between index rows ids_a (n,) and ids_b (n,)."""
    a, d = ids_a[:-1], ids_a[1:]
    b, c = ids_b[:-1], ids_b[1:]
    return np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


def _grid_quads(ids: np.ndarray) -> np.ndarray:
    """Triangles of an (n_i, n_k) index grid (rows i, columns k)."""
    a, b = ids[:-1, :-1].ravel(), ids[1:, :-1].ravel()
    c, d = ids[1:, 1:].ravel(), ids[:-1, 1:].ravel()
    return np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


def _orient(V: np.ndarray, T: np.ndarray, outward: np.ndarray) -> np.ndarray:
    """Flip the whole patch T if its area-weighted normals point against ``outward``
    (per-triangle (F, 3) directions known to point out of the solid)."""
    n, area = triangle_normals(V, T)
    return T if np.sum(area * np.einsum("ij,ij->i", n, outward)) >= 0 else T[:, ::-1]


def _blade_radii(design: PropellerDesign, n_radial: int) -> np.ndarray:
    """Blade mesh radii r/R: sine-spaced (dense at the tip) plus every design radius,
    plus one radius sunk into the hub when the blade starts at or above the hub."""
    x0 = design.r_over_R[0]
    base = x0 + (1.0 - x0) * np.sin(0.5 * np.pi * np.linspace(0.0, 1.0, n_radial))
    h = np.gradient(base)
    dist = np.min(np.abs(base[:, None] - design.r_over_R[None, :]), axis=1)
    keep = dist >= 0.35 * h
    radii = np.unique(np.concatenate([base[keep], design.r_over_R]))
    x_hub = design.hub_radius_mm / design.radius_mm
    if x0 > 0.9 * x_hub:
        radii = np.concatenate([[0.85 * x_hub], radii])
    return radii


def _blade_mesh(design: PropellerDesign, n_chord: int, n_radial: int):
    """One blade: vertices (V, 3) and outward triangles; also the sunk-root x range."""
    radii = _blade_radii(design, n_radial)
    S, P = blade_sections(design, radii, n_chord)
    n_r, K = S.shape[:2]
    ids_s = np.arange(n_r * K).reshape(n_r, K)
    ids_p = n_r * K + ids_s
    # Share the vertices where both sides meet (leading edge, a sharp trailing edge).
    same = np.all(S == P, axis=2)
    ids_p = np.where(same, ids_s, ids_p)
    V = np.concatenate([S.reshape(-1, 3), P.reshape(-1, 3)])

    thick = (S - P).reshape(-1, 3)
    tri_s = _grid_quads(ids_s)
    tri_p = _grid_quads(ids_p)
    out_s = np.mean(thick[tri_s % (n_r * K)], axis=1)
    tri_s = _orient(V, tri_s, out_s)
    tri_p = _orient(V, tri_p, -np.mean(thick[tri_p % (n_r * K)], axis=1))

    centre = 0.5 * (S.mean(axis=1) + P.mean(axis=1))  # (n_r, 3) section centroids
    tri_te = _quads(ids_s[:, -1], ids_p[:, -1])
    row_te = np.minimum(tri_te % (n_r * K) // K, n_r - 1)
    out_te = V[tri_te].mean(axis=1) - centre[row_te[:, 0]]
    tri_te = _orient(V, tri_te, out_te)

    tri_tip = _quads(ids_s[-1], ids_p[-1])
    cen = V[tri_tip].mean(axis=1)
    out_tip = np.stack([np.zeros(len(cen)), cen[:, 1], cen[:, 2]], 1)
    tri_tip = _orient(V, tri_tip, out_tip)

    T = np.concatenate([tri_s, tri_p, tri_te, tri_tip])
    sunk = radii * design.radius_mm < design.hub_radius_mm
    xs = np.concatenate([S[sunk, :, 0].ravel(), P[sunk, :, 0].ravel()])
    return V, T, (float(xs.min()), float(xs.max())) if xs.size else None


def _hub_mesh(design: PropellerDesign, segments: int, fillet_mm: float):
    """Closed hub: a cylinder with flat ends and rounded (quarter-circle) edges,
    a surface of revolution about x, outward wound."""
    L, rh = design.hub_length_mm, design.hub_radius_mm
    f = fillet_mm
    n_end = max(3, segments // 16)
    n_arc = 8
    n_len = int(np.clip(np.ceil((L - 2 * f) / (2 * np.pi * rh / segments)), 2, 400))
    rho_end = np.linspace(0.0, rh - f, n_end)
    ang = np.linspace(0.0, 0.5 * np.pi, n_arc)[1:-1]
    x_arc, rho_arc = -0.5 * L + f - f * np.cos(ang), rh - f + f * np.sin(ang)
    x_mid = np.linspace(-0.5 * L + f, 0.5 * L - f, n_len)
    prof_x = np.concatenate([np.full(n_end, -0.5 * L), x_arc, x_mid, -x_arc[::-1],
                             np.full(n_end, 0.5 * L)])
    prof_r = np.concatenate([rho_end, rho_arc, np.full(n_len, rh), rho_arc[::-1], rho_end[::-1]])
    if f <= 0:  # no fillet: drop the duplicated corner points
        keep = np.ones(prof_x.shape, bool)
        keep[n_end - 1] = keep[-n_end] = False
        prof_x, prof_r = prof_x[keep], prof_r[keep]
    alpha = 2.0 * np.pi * np.arange(segments) / segments
    n_p = prof_x.shape[0]
    V = np.stack([np.repeat(prof_x, segments),
                  (prof_r[:, None] * np.cos(alpha)[None, :]).ravel(),
                  (prof_r[:, None] * np.sin(alpha)[None, :]).ravel()], 1)
    ids = np.arange(n_p * segments).reshape(n_p, segments)
    ids[0, :] = ids[0, 0]  # the two poles: one vertex each
    ids[-1, :] = ids[-1, 0]
    ids = np.concatenate([ids, ids[:, :1]], axis=1)  # close the revolution
    T = _grid_quads(ids)
    T = T[(T[:, 0] != T[:, 1]) & (T[:, 1] != T[:, 2]) & (T[:, 0] != T[:, 2])]
    T = _orient(V, T, V[T].mean(axis=1))  # convex about the origin
    return V, T


def propeller_mesh(
    design: PropellerDesign, n_chord: int = 60, n_radial: int = 40, hub_segments: int = 120
) -> tuple[np.ndarray, np.ndarray]:
    """Triangle soup of the hub and ``Z`` blades (propeller frame, mm), outward wound.

    Each blade is lofted from ``n_radial`` sine-spaced radii plus every design radius
    (so the mesh contains the design sections exactly, see :func:`blade_section_3d`),
    ``n_chord`` points per side from leading to trailing edge, a strip closing a blunt
    trailing edge and a cap at the tip (on the cylinder r = R). Where the blade starts at
    the hub it is continued to 0.85 r_hub inside the hub so that no gap shows. The hub
    (:func:`_hub_mesh`) has its end edges rounded with a fillet of up to 0.15 r_hub,
    reduced where needed so that the sunk roots stay inside its cylindrical part.
    Blade k is blade 0 rotated by 2 pi k / Z about +x. Not watertight (the blades
    penetrate the hub), but every triangle's normal points out of the solid.

    Returns:
        vertices (V, 3) float64 mm, triangles (F, 3) int64.

    Raises:
        ParameterError: bad mesh resolution, or a blade root that would stick out of
            the hub's ends (lengthen ``hub_length_mm``).
    """
    if int(n_chord) < 4 or int(n_radial) < 2 or int(hub_segments) < 8:
        raise ParameterError(
            f"need n_chord >= 4, n_radial >= 2, hub_segments >= 8; got {n_chord}, {n_radial}, {hub_segments}"
        )
    Vb, Tb, root_x = _blade_mesh(design, int(n_chord), int(n_radial))
    half = 0.5 * design.hub_length_mm
    fillet = 0.15 * design.hub_radius_mm
    if root_x is not None:
        room = half - max(abs(root_x[0]), abs(root_x[1]))
        if room <= 0:
            raise ParameterError(
                f"the blade root spans x = {root_x[0]:.2f}..{root_x[1]:.2f} mm inside the hub, "
                f"beyond the hub ends at +-{half:.2f} mm: lengthen hub_length_mm"
            )
        fillet = min(fillet, 0.9 * room)
    Vh, Th = _hub_mesh(design, int(hub_segments), fillet)
    Z = design.blade_count
    ang = 2.0 * np.pi * np.arange(Z) / Z
    c, s = np.cos(ang)[:, None], np.sin(ang)[:, None]
    Vx = np.broadcast_to(Vb[:, 0], (Z, Vb.shape[0]))
    Vy = Vb[None, :, 1] * c - Vb[None, :, 2] * s
    Vz = Vb[None, :, 1] * s + Vb[None, :, 2] * c
    blades_V = np.stack([Vx, Vy, Vz], -1).reshape(-1, 3)
    blades_T = (Tb[None, :, :] + (np.arange(Z) * Vb.shape[0])[:, None, None]).reshape(-1, 3)
    V = np.concatenate([Vh, blades_V])
    T = np.concatenate([Th, blades_T + Vh.shape[0]])
    V, T = compact(V, drop_degenerate(V, T))
    return np.ascontiguousarray(V), np.ascontiguousarray(T, dtype=np.int64)
