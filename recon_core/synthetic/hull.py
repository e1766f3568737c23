"""The Wigley hull: the analytic half-breadth, its triangle mesh and its implicit surface.

Wigley (1934) parabolic hull, the classic analytic benchmark of ship hydrodynamics::

    y(x, z) = B/2 * (1 - (2x/L)^2) * (1 - (z/T)^2),   |x| <= L/2,  -T <= z <= 0

Frame (the ship frame, also the world frame of :func:`hull_scan_setup`): x along the
ship with the bow at +x, y to port, z up, z = 0 the waterline, the keel at z = -T,
midship at the origin. Millimetres.

``asymmetry`` c (default 0, the classic hull) multiplies the half-breadth by
``1 + c * 2x/L``: a fuller bow for c > 0 and a finer stern, so the hull is no longer
symmetric under a half turn about the vertical (real hulls are not; the classic Wigley
hull is, and any layout whose views could swap ends is then truly ambiguous).

Above the waterline the optional freeboard extrudes the waterline vertically up to
z = freeboard (as the OpenFOAM Wigley STL in ``shared/data/hull_wigley_openfoam`` does);
there is no deck lid, so the mesh is an open shell.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError


def _check_dims(length_mm: float, beam_mm: float, draft_mm: float, freeboard_mm: float = 0.0,
                asymmetry: float = 0.0):
    if not np.isfinite(asymmetry) or abs(asymmetry) >= 1.0:
        raise ParameterError(f"Wigley hull: asymmetry must lie in (-1, 1), got {asymmetry!r}")
    vals = {"length_mm": length_mm, "beam_mm": beam_mm, "draft_mm": draft_mm}
    for name, v in vals.items():
        if not np.isfinite(v) or v <= 0:
            raise ParameterError(f"Wigley hull: {name} must be a positive finite number, got {v!r}")
    if not np.isfinite(freeboard_mm) or freeboard_mm < 0:
        raise ParameterError(f"Wigley hull: freeboard_mm must be >= 0, got {freeboard_mm!r}")


def wigley_half_breadth(
    x: np.ndarray,
    z: np.ndarray,
    length_mm: float = 4000.0,
    beam_mm: float = 400.0,
    draft_mm: float = 250.0,
    asymmetry: float = 0.0,
) -> np.ndarray:
    """Analytic Wigley half-breadth y(x, z) >= 0 in mm (vectorised, broadcasting).

    ``y = B/2 (1 - (2x/L)^2)(1 - (z/T)^2)(1 + c 2x/L)`` (c = ``asymmetry``) inside the hull's domain
    ``|x| <= L/2, -T <= z <= 0``; 0 outside it in x or below the keel. Above the
    waterline (z > 0) the formula is not defined; we return the waterline value
    ``y(x, 0)`` (vertical sides, as the freeboard of :func:`wigley_hull_mesh`).
    """
    _check_dims(length_mm, beam_mm, draft_mm, asymmetry=asymmetry)
    x = np.asarray(x, dtype=np.float64)
    z = np.asarray(z, dtype=np.float64)
    xi = 2.0 * x / length_mm
    fx = (1.0 - xi**2) * (1.0 + asymmetry * xi)
    zc = np.minimum(z, 0.0)
    fz = 1.0 - (zc / draft_mm) ** 2
    y = 0.5 * beam_mm * np.clip(fx, 0.0, None) * np.clip(fz, 0.0, None)
    return y


def _grid_triangles(ids: np.ndarray, on_centre: np.ndarray) -> np.ndarray:
    """Split the quads of an (n_a, n_b) vertex-index grid into two triangles each.

    Each quad (a, b, c, d) = (i,j), (i+1,j), (i+1,j+1), (i,j+1) is split along a–c,
    unless that produces a triangle whose three vertices all lie on the centre plane
    (y = 0: keel and stem/stern corners); then along b–d. Winding is (a, b, c): the
    caller flips it where the normal must point the other way.
    """
    a = ids[:-1, :-1].ravel()
    b = ids[1:, :-1].ravel()
    c = ids[1:, 1:].ravel()
    d = ids[:-1, 1:].ravel()
    oc = on_centre
    ca, cb = oc[:-1, :-1].ravel(), oc[1:, :-1].ravel()
    cc, cd = oc[1:, 1:].ravel(), oc[:-1, 1:].ravel()
    use_bd = (ca & cb & cc) | (ca & cc & cd)
    t1 = np.where(use_bd[:, None], np.stack([a, b, d], 1), np.stack([a, b, c], 1))
    t2 = np.where(use_bd[:, None], np.stack([b, c, d], 1), np.stack([a, c, d], 1))
    return np.concatenate([t1, t2]).astype(np.int64)


def wigley_hull_mesh(
    length_mm: float = 4000.0,
    beam_mm: float = 400.0,
    draft_mm: float = 250.0,
    freeboard_mm: float = 0.0,
    n_x: int = 401,
    n_z: int = 61,
    asymmetry: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Triangle mesh of both sides of the Wigley hull.

    Vertices lie exactly on the analytic surface (:func:`wigley_half_breadth`) on a
    regular (x, z) grid of ``n_x`` stations and ``n_z`` waterlines; port (y > 0) and
    starboard (y < 0) share the vertices on the centre plane (keel line, stem and
    stern), so the shell is closed there and open at the top (no deck lid). With
    ``freeboard_mm > 0`` the waterline is extruded vertically up to that height
    (rows spaced like the underwater ones). Triangles are wound so that their normals
    (right-hand rule) point out of the hull.

    Returns:
        vertices (V, 3) float64 mm, triangles (F, 3) int64.
    """
    _check_dims(length_mm, beam_mm, draft_mm, freeboard_mm, asymmetry)
    if int(n_x) < 3 or int(n_z) < 2:
        raise ParameterError(f"Wigley mesh needs n_x >= 3 and n_z >= 2, got {n_x}, {n_z}")
    n_x, n_z = int(n_x), int(n_z)
    xs = np.linspace(-0.5 * length_mm, 0.5 * length_mm, n_x)
    zs = np.linspace(-draft_mm, 0.0, n_z)
    if freeboard_mm > 0:
        dz = draft_mm / (n_z - 1)
        n_fb = max(1, int(np.ceil(freeboard_mm / dz)))
        zs = np.concatenate([zs, np.linspace(0.0, freeboard_mm, n_fb + 1)[1:]])
    X, Z = np.meshgrid(xs, zs, indexing="ij")  # (n_x, n_zt)
    Y = wigley_half_breadth(X, Z, length_mm, beam_mm, draft_mm, asymmetry)
    # Exact zeros on the centre plane (the keel row and the end columns).
    Y[0, :] = Y[-1, :] = 0.0
    Y[:, 0] = 0.0
    on_centre = Y == 0.0

    n_port = X.size
    port_ids = np.arange(n_port).reshape(X.shape)
    # Starboard: new vertices only off the centre plane.
    off = ~on_centre.ravel()
    stbd_flat = np.arange(n_port)
    stbd_flat[off] = n_port + np.arange(int(off.sum()))
    stbd_ids = stbd_flat.reshape(X.shape)

    port_v = np.stack([X.ravel(), Y.ravel(), Z.ravel()], 1)
    stbd_v = port_v[off] * np.array([1.0, -1.0, 1.0])
    vertices = np.concatenate([port_v, stbd_v])

    tri_port = _grid_triangles(port_ids, on_centre)
    tri_stbd = _grid_triangles(stbd_ids, on_centre)
    # Port normals must have +y; the grid winding gives (dx) x (dz) = -y: flip port.
    tri_port = tri_port[:, ::-1]
    triangles = np.ascontiguousarray(np.concatenate([tri_port, tri_stbd]))
    return vertices, triangles


@dataclass(frozen=True)
class WigleySurface:
    """The analytic Wigley hull as an implicit surface ``F(p) = |y| - h(x, z) = 0``.

    Passed as ``surface=`` to :func:`recon_core.synthetic.simulate_scans` so that ray
    hits found on the triangle mesh are refined onto the exact surface (Newton along
    the ray), which removes the mesh's chordal error (~0.01 mm with the default grid).
    ``F`` is in millimetres and ``|grad F| >= 1``, so ``|F|`` bounds the distance to
    the surface. Above the waterline ``h`` is the freeboard's vertical side.
    """

    length_mm: float = 4000.0
    beam_mm: float = 400.0
    draft_mm: float = 250.0
    freeboard_mm: float = 0.0
    asymmetry: float = 0.0

    def __post_init__(self) -> None:
        _check_dims(self.length_mm, self.beam_mm, self.draft_mm, self.freeboard_mm, self.asymmetry)

    def residual(self, points: np.ndarray) -> np.ndarray:
        """(N,) ``|y| - h(x, z)`` in mm for (N, 3) points."""
        p = np.asarray(points, dtype=np.float64)
        h = wigley_half_breadth(p[:, 0], p[:, 2], self.length_mm, self.beam_mm, self.draft_mm,
                                self.asymmetry)
        return np.abs(p[:, 1]) - h

    def gradient(self, points: np.ndarray) -> np.ndarray:
        """(N, 3) gradient of :meth:`residual` (outward normal direction, unnormalised)."""
        p = np.asarray(points, dtype=np.float64)
        L, B, T, c = self.length_mm, self.beam_mm, self.draft_mm, self.asymmetry
        x, z = p[:, 0], np.minimum(p[:, 2], 0.0)
        xi = 2.0 * x / L
        fx = (1.0 - xi**2) * (1.0 + c * xi)
        fz = 1.0 - (z / T) ** 2
        dfx_dx = (2.0 / L) * (-2.0 * xi * (1.0 + c * xi) + c * (1.0 - xi**2))
        dh_dx = 0.5 * B * dfx_dx * fz
        dh_dz = np.where(p[:, 2] < 0.0, 0.5 * B * fx * (-2.0 * z / T**2), 0.0)
        sy = np.where(p[:, 1] >= 0.0, 1.0, -1.0)
        return np.stack([-dh_dx, sy, -dh_dz], 1)
