"""Registration confidence: which rigid motions the overlap geometry leaves free.

Point-to-plane ICP (and our joint refinement) minimises sum (n_k . (p_k - q_k))^2;
to first order a small motion xi = (omega, v) changes each residual by a_k . xi with
a_k = [(q_k - c) x n_k, n_k]. The 6x6 normal matrix ``M = (1/N) sum a_k a_k^T`` is the
curvature of the cost in every direction: an eigenvector with a tiny eigenvalue is a
motion that barely changes the residuals, i.e. the geometry does not fix it (Gelfand,
Ikemoto, Rusinkiewicz & Levoy 2003, "Geometrically stable sampling for the ICP
algorithm", section 3; the same matrix is the information of the pose graph edge).

Two normalisations make the eigenvalues comparable across data sets (Gelfand et al.):
the rotation is taken about the centroid c of the correspondences, and the rotation
part is scaled by the cloud radius rho (``(q - c) x n / rho``), so a unit eigenvector
moves the cloud's outer points and a unit translation by the same amount. Both parts
are then dimensionless and M's eigenvalues lie in [0, 1].

**Flag**: the registration is *weakly constrained* when
``lambda_min / lambda_max < threshold`` (default 0.01: the weakest motion raises the
RMS residual ten times more slowly per mm than the strongest). A plane leaves three
motions free (two slides, one turn about the normal), a cylinder two (slide along and
turn about its axis), a sphere three turns; a long smooth strake is close to a
cylinder. The weakest motion is reported as a screw: rotation axis (direction and a
point), translation direction, and which part dominates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..errors import ParameterError

DEFAULT_THRESHOLD = 0.01


@dataclass(frozen=True, eq=False)
class Confidence:
    """Conditioning of a point-to-plane registration.

    Attributes:
        eigenvalues: (6,) ascending eigenvalues of the normalised normal matrix.
        ratio: eigenvalues[0] / eigenvalues[-1].
        weak: ratio < threshold.
        n_weak: how many eigenvalues are below threshold * largest (free motions).
        weakest: (6,) unit eigenvector (omega * rho, v) of the smallest eigenvalue.
        rotation_share: share (0..1) of the weakest motion that is rotation.
        axis: (3,) unit direction of the weak motion: the rotation axis if rotation
            dominates, else the translation direction.
        axis_point: (3,) a point on the rotation axis (mm), the centroid for a slide.
        centroid: (3,) rotation centre used (mm); radius_mm: the scale rho.
        threshold: the ratio threshold used.
        description: one human-readable line.
    """

    eigenvalues: np.ndarray
    ratio: float
    weak: bool
    n_weak: int
    weakest: np.ndarray
    rotation_share: float
    axis: np.ndarray
    axis_point: np.ndarray
    centroid: np.ndarray
    radius_mm: float
    threshold: float
    description: str

    def to_dict(self) -> dict:
        return {
            "eigenvalues": self.eigenvalues.tolist(),
            "ratio": self.ratio,
            "weak": self.weak,
            "n_weak": self.n_weak,
            "weakest": self.weakest.tolist(),
            "rotation_share": self.rotation_share,
            "axis": self.axis.tolist(),
            "axis_point_mm": self.axis_point.tolist(),
            "centroid_mm": self.centroid.tolist(),
            "radius_mm": self.radius_mm,
            "threshold": self.threshold,
            "description": self.description,
        }


def normal_matrix(
    points: np.ndarray,
    normals: np.ndarray,
    centroid: np.ndarray | None = None,
    radius_mm: float | None = None,
) -> tuple[np.ndarray, np.ndarray, float]:
    """(M (6, 6), centroid (3,), radius) of the scale-balanced point-to-plane normal matrix.

    ``points``, ``normals``: (N, 3) target points and unit normals of the correspondences.
    """
    p = np.asarray(points, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or p.shape != n.shape:
        raise ParameterError(f"points {p.shape} and normals {n.shape} must both be (N, 3)")
    if p.shape[0] < 6:
        raise ParameterError(f"need at least 6 correspondences, got {p.shape[0]}")
    c = p.mean(axis=0) if centroid is None else np.asarray(centroid, dtype=np.float64)
    rho = float(np.sqrt(np.mean(np.sum((p - c) ** 2, axis=1)))) if radius_mm is None else radius_mm
    if not rho > 0:
        raise ParameterError("points coincide: no radius")
    a = np.hstack([np.cross(p - c, n) / rho, n])
    return a.T @ a / p.shape[0], c, rho


def confidence_from_matrix(
    M: np.ndarray, centroid: np.ndarray, radius_mm: float, threshold: float = DEFAULT_THRESHOLD
) -> Confidence:
    """Eigen-analysis of a normalised normal matrix (see :func:`normal_matrix`)."""
    if not 0 < threshold < 1:
        raise ParameterError("threshold must be in (0, 1)")
    w, V = np.linalg.eigh(0.5 * (M + M.T))
    w = np.clip(w, 0.0, None)
    top = max(float(w[-1]), 1e-300)
    e = V[:, 0]
    e_rot, e_tr = e[:3], e[3:]
    share = float(np.sum(e_rot**2))
    omega = e_rot / radius_mm  # rad per unit motion
    if share > 0.5:
        axis = e_rot / np.linalg.norm(e_rot)
        point = centroid + np.cross(omega, e_tr) / float(omega @ omega)
        pitch = float(omega @ e_tr) / float(omega @ omega)
        kind = (f"turns about axis ({axis[0]:+.3f}, {axis[1]:+.3f}, {axis[2]:+.3f}) through "
                f"({point[0]:.1f}, {point[1]:.1f}, {point[2]:.1f}) mm, pitch {pitch:.3g} mm/rad")
    else:
        axis = e_tr / np.linalg.norm(e_tr)
        point = centroid.copy()
        kind = f"slides along ({axis[0]:+.3f}, {axis[1]:+.3f}, {axis[2]:+.3f})"
    ratio = float(w[0] / top)
    weak = ratio < threshold
    n_weak = int(np.sum(w < threshold * top))
    desc = (f"{'weakly constrained' if weak else 'well constrained'}: eigenvalue ratio "
            f"{ratio:.2e} (threshold {threshold:g}, {n_weak} free motion(s)); weakest motion {kind}")
    return Confidence(w, ratio, weak, n_weak, e, share, axis, point, np.asarray(centroid),
                      float(radius_mm), threshold, desc)


def surface_confidence(
    points: np.ndarray, normals: np.ndarray, threshold: float = DEFAULT_THRESHOLD
) -> Confidence:
    """Confidence of registering onto this surface patch (all its points as targets)."""
    M, c, rho = normal_matrix(points, normals)
    return confidence_from_matrix(M, c, rho, threshold)


def pair_confidence(
    points_a: np.ndarray,
    normals_a: np.ndarray,
    points_b: np.ndarray,
    T_a_b: np.ndarray,
    dist_mm: float,
    threshold: float = DEFAULT_THRESHOLD,
    tree_a: cKDTree | None = None,
) -> Confidence:
    """Confidence of a pair registration: the normal matrix over its overlap.

    The correspondences are b's points (moved by ``T_a_b``) with a neighbour of a within
    ``dist_mm``; the matrix uses a's points and normals there (a's frame). ``tree_a``: a
    k-d tree of ``points_a`` to reuse.
    """
    pb = np.asarray(points_b, dtype=np.float64) @ T_a_b[:3, :3].T + T_a_b[:3, 3]
    tree = tree_a if tree_a is not None else cKDTree(points_a)
    d, idx = tree.query(pb, k=1, distance_upper_bound=dist_mm)
    ok = np.isfinite(d)
    if ok.sum() < 6:
        raise ParameterError(f"only {int(ok.sum())} correspondences within {dist_mm} mm")
    sel = np.unique(idx[ok])
    return surface_confidence(np.asarray(points_a)[sel], np.asarray(normals_a)[sel], threshold)


#: a view is flagged when the Z-sigma noise bound of its pose along the weakest motion
#: (mm at its outer points) exceeds the residual noise sigma: the information along
#: that motion is then below Z^2 = 4 fully constraining correspondences
VIEW_SLIP_Z = 2.0


@dataclass(frozen=True, eq=False)
class ViewConstraint:
    """How well all of a view's overlaps together fix its pose (relative to the reference).

    Attributes:
        confidence: :class:`Confidence` of the view's *marginal* normal matrix: the
            joint system's information of this view with every other view free to
            re-adjust (the Schur complement of the others), per unit robust weight,
            rotations about the view's centroid scaled by its largest radius (so a unit
            motion moves its outer points by at most 1 mm).
        information: ``W lambda_min``, the information along the weakest motion in
            fully constraining correspondences (W: the view's summed robust weights).
        slip_mm: expected slip: ``Z sigma / sqrt(W lambda_min)``, the Z-sigma
            (Z = :data:`VIEW_SLIP_Z`, about 95 %) bound of the noise-driven error of the
            pose along the weakest motion, in mm at the view's outer points.
        bias_slip_mm: ``sigma / sqrt(lambda_min)``: how far the view can slide along it
            before the RMS plane residual of its overlaps grows by one noise sigma (in
            quadrature); equally, what a residual bias of one sigma correlated with the
            motion (curvature, edges, calibration) could shift it. Not a bound on the
            actual error, but its scale when the refinement stalls along the motion.
        threshold_mm: sigma, the residual noise (robust scale of the joint step).
        weak: slip_mm > threshold_mm: the data do not fix the pose along the weakest
            motion to within the noise of one point.
    """

    confidence: Confidence
    information: float
    slip_mm: float
    bias_slip_mm: float
    threshold_mm: float
    weak: bool

    def to_dict(self) -> dict:
        return {"weak": self.weak, "slip_mm": self.slip_mm, "bias_slip_mm": self.bias_slip_mm,
                "threshold_mm": self.threshold_mm, "information": self.information,
                "z": VIEW_SLIP_Z, "confidence": self.confidence.to_dict()}

    def note(self, reference: str) -> str:
        """One line for the report when weak ("" otherwise)."""
        if not self.weak:
            return ""
        c = self.confidence
        return (f"weakly constrained: all its overlaps together leave a motion nearly free "
                f"(relative to view {reference!r}); it {c.description.split('weakest motion ')[-1]}"
                f"; pinned by the information of {self.information:.3g} correspondence(s) "
                f"(flag below {VIEW_SLIP_Z**2:g}): expected slip {self.slip_mm:.3g} mm "
                f"({VIEW_SLIP_Z:g} sigma) > noise {self.threshold_mm:.3g} mm; a residual bias "
                f"of one noise sigma would hide {self.bias_slip_mm:.3g} mm along it")


def view_constraints(
    information: np.ndarray,
    weight: np.ndarray,
    centre: np.ndarray,
    centroids: np.ndarray,
    radii: np.ndarray,
    ref: int,
    members: list[int],
    sigma_mm: float,
    z: float = VIEW_SLIP_Z,
) -> dict[int, ViewConstraint]:
    """Per member view except the reference: :class:`ViewConstraint` from the joint system.

    ``information`` is the (6n, 6n) Gauss-Newton matrix ``sum w a a^T`` of the joint
    refinement (:mod:`.joint`, twists (omega, v) about ``centre``, world frame),
    ``weight`` each view's summed robust weights, ``centroids`` / ``radii`` each view's
    world centroid and largest radius, ``sigma_mm`` the robust residual scale. The
    covariance of the members' poses with the reference held fixed is
    ``sigma^2 H^-1`` (Cramer-Rao, Gauss-Newton); a view's marginal information is the
    inverse of its 6x6 covariance block, so a group of views that are rigid among
    themselves but slide together on another view's strip shows the slide in each.
    """
    n = weight.shape[0]
    free = [k for k in members if k != ref]
    out: dict[int, ViewConstraint] = {}
    if not free or information is None:
        return out
    idx = np.concatenate([np.arange(6 * k, 6 * k + 6) for k in free])
    Hf = information[np.ix_(idx, idx)]
    Hf = 0.5 * (Hf + Hf.T)
    # Jacobi scaling, and a ridge of 1e-12 of the diagonal: an exactly free motion gets
    # a huge variance (a pseudo-inverse would call it perfectly known)
    dg = np.diag(Hf)
    s = 1.0 / np.sqrt(np.maximum(dg, 1e-12 * max(float(dg.max()), 1e-300)))
    C = np.linalg.inv(Hf * s[:, None] * s[None, :] + 1e-12 * np.eye(idx.size))
    C = C * s[:, None] * s[None, :]
    for c, k in enumerate(free):
        if not 0 <= k < n or weight[k] <= 0:
            continue
        Ck = C[6 * c : 6 * c + 6, 6 * c : 6 * c + 6]
        S = np.linalg.inv(0.5 * (Ck + Ck.T))
        ck = np.asarray(centroids[k], dtype=np.float64) - centre
        rho = float(radii[k])
        cx = np.array([[0.0, -ck[2], ck[1]], [ck[2], 0.0, -ck[0]], [-ck[1], ck[0], 0.0]])
        # xi = Pinv y, y = (omega rho, v + omega x c_k): the twist about the view's centroid
        Pinv = np.zeros((6, 6))
        Pinv[:3, :3] = np.eye(3) / rho
        Pinv[3:, :3] = cx / rho
        Pinv[3:, 3:] = np.eye(3)
        G = Pinv.T @ S @ Pinv / float(weight[k])
        conf = confidence_from_matrix(G, np.asarray(centroids[k], dtype=np.float64), rho)
        lam = max(float(conf.eigenvalues[0]), 1e-300)
        info = float(weight[k]) * lam
        slip = float(z * sigma_mm / np.sqrt(info))
        out[k] = ViewConstraint(conf, info, slip, float(sigma_mm / np.sqrt(lam)),
                                float(sigma_mm), slip > sigma_mm)
    return out
