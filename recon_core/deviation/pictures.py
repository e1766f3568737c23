"""Deviation pictures: the colour-mapped cloud (the paper's figs. 11 and 17) and a histogram.

The cloud picture is an orthographic view rasterised with numpy into an image
buffer with a z-buffer (a matplotlib scatter of a million points takes tens of
seconds): per pixel the front depth, and the colour of the mean deviation of the
points within a thin layer behind it (the front point alone would bias noisy
clouds towards the viewer's side, i.e. towards one sign).
Empty pixels within ``point_size_px`` of drawn ones take the mean deviation of
their drawn neighbours in the front layer (a depth-aware dilation), so sparse
clouds read as surfaces.
matplotlib (Agg canvas, no pyplot state) only frames the buffer and draws the
colour bar in millimetres. Default view: along the axis of least extent (the
smallest principal axis), image x along the largest.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from ..errors import ExportError, ParameterError
from .stats import DeviationStats

_NEIGHBOURS = [(dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dy, dx) != (0, 0)]
_GREY = np.array([0.6, 0.6, 0.6, 1.0])


@dataclass(frozen=True, eq=False)
class DeviationImage:
    """What was drawn: ``rgba`` (H, W, 4) uint8 buffer (transparent where empty),
    ``deviation_px`` (H, W) float64 the deviation each pixel shows (NaN where empty),
    ``basis`` (3, 3) rows = image x, image y, towards the viewer; ``extent_mm``
    (x0, x1, y0, y1) in the image plane; ``color_range_mm``; ``pixels_drawn``."""

    rgba: np.ndarray
    deviation_px: np.ndarray
    basis: np.ndarray
    extent_mm: tuple[float, float, float, float]
    color_range_mm: tuple[float, float]
    pixels_drawn: int


def view_basis(points: np.ndarray, view_direction: np.ndarray | None = None) -> np.ndarray:
    """(3, 3) rows e1 (image right), e2 (image up), e3 (towards the viewer), right-handed.

    ``view_direction`` is where the camera looks; default: along the axis of least
    extent (principal axes of at most 100 k evenly taken points).
    """
    sample = points[:: max(1, len(points) // 100_000)]
    c = sample - sample.mean(axis=0)
    if view_direction is None:
        _, vecs = np.linalg.eigh(c.T @ c)
        e3 = vecs[:, 0]
        e3 = e3 if e3[np.argmax(np.abs(e3))] > 0 else -e3
    else:
        vd = np.asarray(view_direction, dtype=float)
        if vd.shape != (3,) or not np.linalg.norm(vd) > 0:
            raise ParameterError(f"view direction must be a non-zero 3-vector, got {vd}")
        e3 = -vd / np.linalg.norm(vd)
    # image x: the largest extent within the image plane
    flat = c - np.outer(c @ e3, e3)
    _, vecs = np.linalg.eigh(flat.T @ flat)
    e1 = vecs[:, 2] - (vecs[:, 2] @ e3) * e3
    e1 /= np.linalg.norm(e1)
    e1 = e1 if e1[np.argmax(np.abs(e1))] > 0 else -e1
    e2 = np.cross(e3, e1)
    return np.stack([e1, e2, e3])


def default_color_range(d: np.ndarray) -> tuple[float, float]:
    """Symmetric ±max(|p1|, |p99|) (outliers do not wash the colours out)."""
    if d.size == 0:
        return -1e-3, 1e-3
    m = float(np.max(np.abs(np.percentile(d, [1, 99]))))
    m = m if m > 0 else 1e-3
    return -m, m


def _cmap(name: str):
    import matplotlib

    try:
        return matplotlib.colormaps[name]
    except KeyError as exc:
        raise ParameterError(f"unknown matplotlib colormap {name!r}") from exc


def rasterize_deviation(
    points: np.ndarray,
    deviation: np.ndarray,
    *,
    view_direction: np.ndarray | None = None,
    width_px: int = 1600,
    height_px: int = 1000,
    color_range_mm: tuple[float, float] | None = None,
    colormap: str = "RdBu_r",
    point_size_px: int = 1,
    grey: np.ndarray | None = None,
) -> DeviationImage:
    """Orthographic z-buffered picture of ``points`` (N, 3) coloured by ``deviation`` (N,).

    ``grey`` (N,) bool marks points drawn grey (outside the surfaces, not a deviation).
    """
    pts = np.asarray(points, dtype=float)
    dev = np.asarray(deviation, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) == 0 or dev.shape != (len(pts),):
        raise ParameterError(
            f"need (N, 3) points and (N,) deviations, got {pts.shape}, {dev.shape}"
        )
    if width_px < 2 or height_px < 2:
        raise ParameterError("picture must be at least 2 x 2 pixels")
    grey = np.zeros(len(pts), dtype=bool) if grey is None else np.asarray(grey, dtype=bool)
    lo, hi = color_range_mm or default_color_range(dev[~grey])
    basis = view_basis(pts, view_direction)
    xyz = np.stack([pts[:, 0] * b[0] + pts[:, 1] * b[1] + pts[:, 2] * b[2] for b in basis], axis=1)
    x0, y0 = xyz[:, 0].min(), xyz[:, 1].min()
    x1, y1 = xyz[:, 0].max(), xyz[:, 1].max()
    span = max(x1 - x0, y1 - y0, 1e-9)
    scale = min(
        (width_px - 1) / max(x1 - x0, span * 1e-6), (height_px - 1) / max(y1 - y0, span * 1e-6)
    )
    W = int(np.floor((x1 - x0) * scale)) + 1
    H = int(np.floor((y1 - y0) * scale)) + 1
    ix = np.minimum(((xyz[:, 0] - x0) * scale).astype(np.int64), W - 1)
    iy = np.minimum(((y1 - xyz[:, 1]) * scale).astype(np.int64), H - 1)
    pix = iy * W + ix
    z = xyz[:, 2]
    # z-buffer: the front depth of every pixel, then the mean deviation of the points
    # in its visible layer (within layer_mm of the front). Taking the single front
    # point would favour points on the viewer's side of the surface, i.e. bias the
    # picture towards positive deviations wherever several points share a pixel.
    front = np.full(H * W, -np.inf)
    np.maximum.at(front, pix, z)
    layer_mm = max(5.0 / scale, 2.0 * max(abs(lo), abs(hi)))
    vis = z >= front[pix] - layer_mm
    pv = pix[vis]
    n_vis = np.bincount(pv, minlength=H * W).astype(float)
    drawn = n_vis > 0
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_dev = np.bincount(pv, weights=dev[vis], minlength=H * W) / n_vis
        grey_frac = np.bincount(pv, weights=grey[vis].astype(float), minlength=H * W) / n_vis
    depth = np.where(drawn, front, -np.inf).reshape(H, W)
    mean_dev, grey_frac = mean_dev.reshape(H, W), grey_frac.reshape(H, W)
    for _ in range(point_size_px):
        depth, mean_dev, grey_frac = _dilate(depth, mean_dev, grey_frac, layer_mm)
    drawn = np.isfinite(depth)
    lut = np.asarray(_cmap(colormap)(np.linspace(0.0, 1.0, 1024)))
    k = np.clip(((mean_dev[drawn] - lo) / (hi - lo) * 1023 + 0.5).astype(np.int64), 0, 1023)
    colours = lut[k]
    colours[grey_frac[drawn] > 0.5] = _GREY  # mostly points outside the surfaces
    rgba = np.zeros((H, W, 4))
    rgba[drawn] = colours
    return DeviationImage(
        rgba=(rgba * 255 + 0.5).astype(np.uint8),
        deviation_px=np.where(drawn, mean_dev, np.nan),
        basis=basis,
        extent_mm=(float(x0), float(x0 + (W - 1) / scale), float(y1 - (H - 1) / scale), float(y1)),
        color_range_mm=(float(lo), float(hi)),
        pixels_drawn=int(np.isfinite(depth).sum()),
    )


def _dilate(
    depth: np.ndarray, dev: np.ndarray, grey: np.ndarray, layer_mm: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Empty pixels take the mean of their drawn 8-neighbours in the front layer.

    (Not the front-most neighbour alone: that would again favour one sign.)
    """
    H, W = depth.shape

    def shifted(a: np.ndarray, fill: float) -> np.ndarray:
        pad = np.full((H + 2, W + 2), fill)
        pad[1:-1, 1:-1] = a
        return np.stack([pad[1 + dy : H + 1 + dy, 1 + dx : W + 1 + dx] for dy, dx in _NEIGHBOURS])

    sd = shifted(depth, -np.inf)
    front = sd.max(axis=0)
    take = ~np.isfinite(depth) & np.isfinite(front)
    ok = np.isfinite(sd) & (sd >= front - layer_mm)
    n = ok.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mdev = np.where(ok, shifted(np.nan_to_num(dev), 0.0), 0.0).sum(axis=0) / n
        mgrey = np.where(ok, shifted(np.nan_to_num(grey), 0.0), 0.0).sum(axis=0) / n
    return (np.where(take, front, depth), np.where(take, mdev, dev), np.where(take, mgrey, grey))


def _save(fig, path: str | os.PathLike) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    try:
        fig.savefig(os.fspath(path), dpi=fig.dpi)
    except OSError as exc:
        raise ExportError(f"{path}: cannot write picture ({exc})") from exc


def _axis_label(e: np.ndarray) -> str:
    return "mm along (" + ", ".join(f"{c:+.2f}" for c in e) + ")"


def plot_deviation_image(
    path: str | os.PathLike,
    image: DeviationImage,
    *,
    title: str = "Signed deviation",
    colormap: str = "RdBu_r",
) -> None:
    """Frame a :class:`DeviationImage` with axes in mm and a colour bar; write a PNG."""
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    from matplotlib.figure import Figure

    H, W = image.rgba.shape[:2]
    dpi = 100
    fig = Figure(figsize=(W / dpi + 2.2, H / dpi + 1.2), dpi=dpi)
    ax = fig.add_axes(
        (
            0.9 / (W / dpi + 2.2),
            0.8 / (H / dpi + 1.2),
            W / dpi / (W / dpi + 2.2),
            H / dpi / (H / dpi + 1.2),
        )
    )
    ax.imshow(image.rgba, extent=image.extent_mm, interpolation="nearest", origin="upper")
    ax.set_xlabel(_axis_label(image.basis[0]))
    ax.set_ylabel(_axis_label(image.basis[1]))
    ax.set_title(title)
    lo, hi = image.color_range_mm
    cax = fig.add_axes(
        (
            1.0 - 1.1 / (W / dpi + 2.2),
            0.8 / (H / dpi + 1.2),
            0.25 / (W / dpi + 2.2),
            H / dpi / (H / dpi + 1.2),
        )
    )
    fig.colorbar(
        ScalarMappable(Normalize(lo, hi), _cmap(colormap)),
        cax=cax,
        label="deviation (mm)",
        extend="both",
    )
    _save(fig, path)


def plot_deviation_histogram(
    path: str | os.PathLike, stats: DeviationStats, *, title: str = "Deviation histogram"
) -> None:
    """Histogram PNG with the ±tolerance band and the main range (p5..p95) marked."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, 4.5), dpi=100)
    ax = fig.add_subplot()
    edges, counts = stats.histogram_edges_mm, stats.histogram_counts
    ax.bar(
        edges[:-1],
        counts,
        width=np.diff(edges),
        align="edge",
        color="#4c72b0",
        edgecolor="white",
        linewidth=0.3,
    )
    tol = stats.tolerance_mm
    share = "" if stats.within_tolerance is None else f" ({100 * stats.within_tolerance:.1f} %)"
    ax.axvspan(-tol, tol, color="#55a868", alpha=0.18, label=f"±{tol:g} mm tolerance{share}")
    if stats.main_range_mm is not None:
        p5, p95 = stats.main_range_mm
        for x in (p5, p95):
            ax.axvline(x, color="#c44e52", linestyle="--", linewidth=1.2)
        ax.axvspan(
            p5,
            p95,
            ymin=0.97,
            ymax=1.0,
            color="#c44e52",
            alpha=0.8,
            label=f"main range p5..p95: {p5:.3f} .. {p95:.3f} mm",
        )
    ax.set_xlabel("signed deviation (mm)")
    ax.set_ylabel("points")
    ax.set_title(f"{title}: {stats.count} points")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    _save(fig, path)


def render_deviation_picture(
    path: str | os.PathLike,
    points: np.ndarray,
    deviation: np.ndarray,
    *,
    view_direction: np.ndarray | None = None,
    width_px: int = 1600,
    height_px: int = 1000,
    color_range_mm: tuple[float, float] | None = None,
    colormap: str = "RdBu_r",
    point_size_px: int = 1,
    grey: np.ndarray | None = None,
    title: str = "Signed deviation",
) -> DeviationImage:
    """Rasterise and write the colour-mapped deviation PNG in one call."""
    image = rasterize_deviation(
        points,
        deviation,
        view_direction=view_direction,
        width_px=width_px,
        height_px=height_px,
        color_range_mm=color_range_mm,
        colormap=colormap,
        point_size_px=point_size_px,
        grey=grey,
    )
    plot_deviation_image(path, image, title=title, colormap=colormap)
    return image
