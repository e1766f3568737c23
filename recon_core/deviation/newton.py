"""Point inversion on one patch by Newton's method (*The NURBS Book* §6.1, eq. 6.3-6.8).

For a point P and the patch S(u, v), with r = S - P, the foot point solves

    f(u, v) = r . S_u = 0,     g(u, v) = r . S_v = 0,

and a Newton step solves J [du, dv]^T = -[f, g]^T with

    J = | |S_u|^2 + r . S_uu    S_u . S_v + r . S_uv |
        | S_u . S_v + r . S_uv  |S_v|^2 + r . S_vv   |          (eq. 6.7)

Departures from the book, each for robustness or speed:

* vectorised over all points; a point leaves the loop as soon as it converges, so
  later iterations only evaluate the few that did not;
* where J is not positive definite (a point beyond a centre of curvature, where
  the Newton direction leads to a maximum), the Gauss-Newton matrix (r terms
  dropped, always positive definite on a regular patch) is used instead;
* a step that increases |r| is halved (a backtracking safeguard the book omits);
* the domain constraint is handled as an active set instead of plain clamping:
  at a boundary whose gradient points out of the domain, that parameter is held
  and a 1-D Newton step is taken along the boundary (so corner and edge foot
  points converge as well); on closed directions (cylinders) the parameter wraps;
* the stopping tests. The book's third criterion, the step length on the surface
  |du S_u + dv S_v| <= tol_mm; and for polynomial patches a bound: per knot cell
  the third derivatives are bounded from the power-basis coefficients, which bounds
  how far the foot point after this step can be from the exact one and how far its
  distance can be off (:func:`_bounded_step_ok`); when that is within ``foot_tol_mm``
  along the surface and 1e-10 mm in the distance, the step is the last. From a
  tessellation seed that holds after the first step for nearly every point.
  The last step is not re-evaluated: the foot point, S_u and S_v at u + du, v + dv
  come from the second-order Taylor expansion already at hand (its remainder is part
  of the bound; for the step-length test it is <= |S'''| |step|^3 / 6, ~1e-13 mm
  for a 1e-4 mm step on surfaces with feature radii above a millimetre).

The signed distance is d = (P - S) . n with n = S_u x S_v / |S_u x S_v| (the
shells are open: no inside test). For a foot point held on the patch boundary,
P - S is no longer along n; there d = sign((P - S) . n) |P - S|, the distance to
the patch, and ``tangential_mm`` says how far P lies beyond the edge.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .evaluate import PatchEvaluator

_MAX_HALVINGS = 30


@dataclass(frozen=True, eq=False)
class NewtonResult:
    """Per point, in the evaluator's shifted frame. Arrays (N,) unless stated.

    distance: signed distance, mm. foot: (N, 3) foot points. normal: (N, 3) unit
    normals S_u x S_v. uv: (N, 2). on_boundary: the foot is held on a patch edge.
    tangential_mm: |(P - S) - ((P - S) . n) n|, ~0 for interior feet.
    converged: the step test was met and the normal is defined.
    evaluations: how many surface evaluations the point needed.
    """

    distance: np.ndarray
    foot: np.ndarray
    normal: np.ndarray
    uv: np.ndarray
    on_boundary: np.ndarray
    tangential_mm: np.ndarray
    converged: np.ndarray
    evaluations: np.ndarray


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("ij,ij->j", a, b)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.stack(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def closed_directions(ev: PatchEvaluator, rel_tol: float = 1e-9) -> tuple[bool, bool]:
    """Whether the patch closes on itself in u and in v (S(u0, v) == S(u1, v))."""
    (u0, u1), (v0, v1) = ev.domain
    s = np.linspace(0.0, 1.0, 17)
    pu, pv = u0 + (u1 - u0) * s, v0 + (v1 - v0) * s
    edge = ev.evaluate(
        np.r_[np.full(17, u0), np.full(17, u1), pu, pu],
        np.r_[pv, pv, np.full(17, v0), np.full(17, v1)],
        0,
    )[0]
    size = max(1.0, float(np.ptp(edge, axis=1).max()))
    closed_u = float(np.abs(edge[:, :17] - edge[:, 17:34]).max()) <= rel_tol * size
    closed_v = float(np.abs(edge[:, 34:51] - edge[:, 51:]).max()) <= rel_tol * size
    return closed_u, closed_v


def newton_project(
    ev: PatchEvaluator,
    points: np.ndarray,
    uv0: np.ndarray,
    *,
    tol_mm: float = 1e-4,
    max_iter: int = 20,
    closed: tuple[bool, bool] | None = None,
    foot_tol_mm: float = 1e-3,
) -> NewtonResult:
    """Foot points of ``points`` (N, 3) (shifted frame) on one patch, from seeds ``uv0`` (N, 2)."""
    P = np.ascontiguousarray(points.T, dtype=float)  # (3, N)
    n = P.shape[1]
    (u0, u1), (v0, v1) = ev.domain
    closed_u, closed_v = closed if closed is not None else closed_directions(ev)
    u = np.clip(uv0[:, 0].astype(float), u0, u1)
    v = np.clip(uv0[:, 1].astype(float), v0, v1)

    foot, Su_f, Sv_f = np.zeros((3, n)), np.zeros((3, n)), np.zeros((3, n))
    converged = np.zeros(n, dtype=bool)
    evaluations = np.zeros(n, dtype=np.int32)
    best_r2 = np.full(n, np.inf)
    prev_u, prev_v = u.copy(), v.copy()
    step_u, step_v = np.zeros(n), np.zeros(n)
    halvings = np.zeros(n, dtype=np.int32)

    m3_near = None if ev.cell_bounds is None else _neighbourhood_max(ev)
    h_min = (float(1.0 / ev.inv_hu.max()), float(1.0 / ev.inv_hv.max()))
    act = np.arange(n)
    for _ in range(max_iter):
        if act.size == 0:
            break
        ua, va = u[act], v[act]
        E, cells = ev.evaluate(ua, va, 2, return_cells=True)  # S, S_u, S_v, S_uu, S_uv, S_vv
        evaluations[act] += 1
        r = E[0] - (P if act.size == n else P[:, act])
        r2 = np.einsum("ij,ij->j", r, r)

        # backtracking: a step that made |r| larger is halved and re-evaluated
        worse = r2 > best_r2[act] * (1.0 + 1e-12) + 1e-24
        retry = act[:0]
        if np.any(worse):
            w = act[worse]
            halvings[w] += 1
            give_up = halvings[w] > _MAX_HALVINGS
            retry = w[~give_up]
            step_u[retry] *= 0.5
            step_v[retry] *= 0.5
            u[retry] = _wrap(prev_u[retry] + step_u[retry], u0, u1, closed_u)
            v[retry] = _wrap(prev_v[retry] + step_v[retry], v0, v1, closed_v)
            # no further progress possible: keep this evaluation, not converged
            g_idx = np.flatnonzero(worse)[give_up]
            foot[:, w[give_up]] = E[0][:, g_idx]
            Su_f[:, w[give_up]] = E[1][:, g_idx]
            Sv_f[:, w[give_up]] = E[2][:, g_idx]
            ok = ~worse
            act, ua, va, E, r, r2 = act[ok], ua[ok], va[ok], E[:, :, ok], r[:, ok], r2[ok]
            cells = cells[ok]
        best_r2[act] = r2

        du, dv, lam, guu, gvv = _step(E, r, ua, va, (u0, u1, v0, v1), (closed_u, closed_v))
        raw_u, raw_v = du, dv
        un, vn = ua + du, va + dv
        if closed_u:
            un = u0 + np.mod(un - u0, u1 - u0)
        else:  # clamp (eq. 6.8 ff.) and take the clamped step as the step
            un = np.clip(un, u0, u1)
            du = un - ua
        if closed_v:
            vn = v0 + np.mod(vn - v0, v1 - v0)
        else:
            vn = np.clip(vn, v0, v1)
            dv = vn - va
        step = E[1] * du + E[2] * dv
        done = np.einsum("ij,ij->j", step, step) <= tol_mm * tol_mm
        if m3_near is not None:  # a clamped step is no Newton step: no shortcut there
            inside = (
                (raw_u >= u0 - ua) & (raw_u <= u1 - ua) & (raw_v >= v0 - va) & (raw_v <= v1 - va)
            )
            lam = np.where(inside | (closed_u and closed_v), lam, 0.0)
            m1 = np.sqrt(np.maximum(guu, gvv))
            done |= _bounded_step_ok(E, r2, m1, du, dv, lam, m3_near[cells], h_min, foot_tol_mm)

        # converged: the last step through the Taylor expansion (see module doc)
        Tf, Tu, Tv = _taylor(E, step, du, dv)
        # stored for every active point (points still iterating are overwritten later)
        if act.size == n and act[-1] == n - 1:  # every point, in order (first iteration)
            foot, Su_f, Sv_f = Tf, Tu, Tv
        else:
            foot[:, act], Su_f[:, act], Sv_f[:, act] = Tf, Tu, Tv
        d_i = act[done]
        converged[d_i] = True

        go = ~done
        g_i = act[go]
        prev_u[g_i], prev_v[g_i] = ua[go], va[go]
        step_u[g_i], step_v[g_i] = du[go], dv[go]
        u[act], v[act] = un, vn
        act = np.concatenate([g_i, retry])

    if act.size:  # out of iterations: report the last iterate, not converged
        S, Su, Sv = ev.evaluate(u[act], v[act], 1)
        evaluations[act] += 1
        foot[:, act], Su_f[:, act], Sv_f[:, act] = S, Su, Sv

    nrm = _cross(Su_f, Sv_f)
    length = np.sqrt(_dot(nrm, nrm))
    good_normal = length > 0
    nrm = np.divide(nrm, length, out=np.zeros_like(nrm), where=good_normal)
    diff = P - foot
    dn = _dot(diff, nrm)
    full = np.sqrt(_dot(diff, diff))
    tangential = np.sqrt(np.maximum(full * full - dn * dn, 0.0))
    on_boundary = np.zeros(n, dtype=bool)
    if not closed_u:
        on_boundary |= (u <= u0) | (u >= u1)
    if not closed_v:
        on_boundary |= (v <= v0) | (v >= v1)
    distance = np.where(on_boundary, np.where(dn < 0, -full, full), dn)
    return NewtonResult(
        distance=distance,
        foot=foot.T.copy(),
        normal=nrm.T.copy(),
        uv=np.stack([u, v], axis=1),
        on_boundary=on_boundary,
        tangential_mm=tangential,
        converged=converged & good_normal,
        evaluations=evaluations,
    )


def _taylor(
    E: np.ndarray, step: np.ndarray, du: np.ndarray, dv: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """S, S_u, S_v at (u + du, v + dv) from the expansion at (u, v): orders 2, 1, 1."""
    tmp = np.empty_like(step)
    foot = np.multiply(E[3], 0.5 * du * du)
    foot += np.multiply(E[4], du * dv, out=tmp)
    foot += np.multiply(E[5], 0.5 * dv * dv, out=tmp)
    foot += step
    foot += E[0]
    su = np.multiply(E[3], du)
    su += np.multiply(E[4], dv, out=tmp)
    su += E[1]
    sv = np.multiply(E[4], du)
    sv += np.multiply(E[5], dv, out=tmp)
    sv += E[2]
    return foot, su, sv


def _wrap(x: np.ndarray, lo: float, hi: float, closed: bool) -> np.ndarray:
    return lo + np.mod(x - lo, hi - lo) if closed else x


def _step(
    E: np.ndarray,
    r: np.ndarray,
    ua: np.ndarray,
    va: np.ndarray,
    bounds: tuple[float, float, float, float],
    closed: tuple[bool, bool],
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Newton step (eq. 6.6-6.7), Gauss-Newton where J is not PD, active set at edges."""
    u0, u1, v0, v1 = bounds
    rd = np.einsum("kij,ij->kj", E[1:], r)  # r.S_u, r.S_v, r.S_uu, r.S_uv, r.S_vv
    f, g = rd[0], rd[1]
    guu = np.einsum("ij,ij->j", E[1], E[1])
    guv = np.einsum("ij,ij->j", E[1], E[2])
    gvv = np.einsum("ij,ij->j", E[2], E[2])
    a11, a12, a22 = guu + rd[2], guv + rd[3], gvv + rd[4]
    det = a11 * a22 - a12 * a12
    pd = (a11 > 0) & (a22 > 0) & (det > 1e-12 * guu * gvv)
    if not np.all(pd):  # Gauss-Newton plus a tiny Levenberg-Marquardt term
        lm = 1e-14 * (guu + gvv)
        a11 = np.where(pd, a11, guu + lm)
        a12 = np.where(pd, a12, guv)
        a22 = np.where(pd, a22, gvv + lm)
        det = np.where(pd, det, a11 * a22 - a12 * a12)
    with np.errstate(divide="ignore", invalid="ignore"):
        du = (a12 * g - a22 * f) / det
        dv = (a12 * f - a11 * g) / det
        # active set on the domain boundary (KKT: the gradient points outwards)
        fix_u = np.zeros(ua.shape, dtype=bool)
        fix_v = np.zeros(va.shape, dtype=bool)
        if not closed[0]:
            fix_u = ((ua <= u0) & (f > 0)) | ((ua >= u1) & (f < 0))
        if not closed[1]:
            fix_v = ((va <= v0) & (g > 0)) | ((va >= v1) & (g < 0))
        if np.any(fix_u) or np.any(fix_v):
            only_u, only_v = fix_u & ~fix_v, fix_v & ~fix_u
            du = np.where(fix_u, 0.0, np.where(only_v, -f / a11, du))
            dv = np.where(fix_v, 0.0, np.where(only_u, -g / a22, dv))
    bad = ~(np.isfinite(du) & np.isfinite(dv))
    if np.any(bad):
        du[bad] = 0.0
        dv[bad] = 0.0
    # smallest eigenvalue of the Newton matrix where it is the true Hessian (else 0)
    half_tr, half_df = 0.5 * (a11 + a22), 0.5 * (a11 - a22)
    lam = np.where(pd & ~fix_u & ~fix_v, half_tr - np.sqrt(half_df * half_df + a12 * a12), 0.0)
    return du, dv, lam, guu, gvv


#: accept a Newton step without re-evaluation when the bounds of :func:`_bounded_step_ok`
#: guarantee an error of the signed distance of at most DIST_TOL_MM (and of the foot
#: point along the surface of at most ``foot_tol_mm``, an argument)
DIST_TOL_MM = 1e-10


def _neighbourhood_max(ev: PatchEvaluator) -> np.ndarray:
    """(cells,) max of the third-derivative bound over each cell and its 8 neighbours."""
    assert ev.cell_bounds is not None
    m3 = ev.cell_bounds[2].reshape(-1, ev.n_cells_v)
    pad = np.pad(m3, 1, mode="edge")
    h, w = m3.shape
    near = np.max(
        [pad[1 + i : h + 1 + i, 1 + j : w + 1 + j] for i in (-1, 0, 1) for j in (-1, 0, 1)], axis=0
    )
    return near.reshape(-1)


def _bounded_step_ok(
    E: np.ndarray,
    r2: np.ndarray,
    m1: np.ndarray,
    du: np.ndarray,
    dv: np.ndarray,
    lam: np.ndarray,
    m3: np.ndarray,
    h_min: tuple[float, float],
    foot_tol_mm: float,
) -> np.ndarray:
    """Whether a Taylor-evaluated Newton step is final, by explicit error bounds.

    Polynomial (non-rational) patches only. With l = |du| + |dv| and M3 the largest
    third-partial bound of the cell and its neighbours (the step is at most the
    narrowest knot span in each direction, so it stays within them), m1 and m2 the
    largest first and second partials at the start plus their growth along the step:

    * the second-order expansion of S is off by at most M3 l^3 / 6 (Taylor's remainder);
    * after an exact Newton step the gradient of F = |S - P|^2 / 2 is the remainder of
      its own expansion, |grad F| <= sqrt(2) F3 l^2 / 2, where F3 = 3 m1 m2 + |r| M3
      bounds the third derivatives of F along the step; with lambda the smallest
      eigenvalue of the Hessian (minus its possible change 2 F3 l along the step), the
      parameters are within e = sqrt(2) |grad F| / lambda of the exact foot point, the
      foot point within sqrt(2) m1 e along the surface;
    * d(u, v) = (P - S) . n is stationary at the foot point, with second derivatives
      at most m2 + |r| m2^2 / lambda (second fundamental form, plus |d| times the
      third), so the distance is off by at most that times e^2, plus the Taylor term.

    Accepted when the distance bound is <= DIST_TOL_MM and the foot bound <= foot_tol_mm.
    """
    l1 = np.abs(du) + np.abs(dv)
    m2 = np.sqrt(np.max([np.einsum("ij,ij->j", E[k], E[k]) for k in (3, 4, 5)], axis=0))
    m2s = m2 + m3 * l1
    m1s = m1 + m2s * l1
    r = np.sqrt(r2) + m1s * l1
    F3 = 3.0 * m1s * m2s + r * m3
    lam_eff = lam - 2.0 * F3 * l1
    taylor = m3 * l1**3 / 6.0
    with np.errstate(divide="ignore", invalid="ignore"):
        e = np.sqrt(2.0) * (np.sqrt(2.0) * 0.5 * F3 * l1 * l1) / lam_eff
        dist_err = (m2s + r * m2s * m2s / lam_eff) * e * e + taylor
        foot_err = np.sqrt(2.0) * m1s * e
    return (
        (lam_eff > 0)
        & (dist_err <= DIST_TOL_MM)
        & (foot_err <= foot_tol_mm)
        & (np.abs(du) <= h_min[0])
        & (np.abs(dv) <= h_min[1])
    )
