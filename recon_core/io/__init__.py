"""Scan readers and writers: every supported file becomes a list of :class:`View`.

``read_scan(path)`` picks the reader by content, then extension
(:mod:`recon_core.io.detect`); ``probe_scan(path)`` checks the header without reading
the points; ``write_ply`` / ``write_views_e57`` write scans back.

Units (DESIGN §5): points come out in millimetres, float64. The file unit is metres
for E57 (the standard fixes it) and for LAS/LAZ (unless the header declares its
linear unit: GeoTIFF ProjLinearUnits / VerticalUnits keys or the WKT's UNIT, e.g.
the Autzen samples in international feet); millimetres for PLY, PCD and text.
``unit=`` ("mm", "cm", "m", "in", "ft") overrides whatever the file says.

Every bad file raises :class:`recon_core.errors.ScanReadError` naming the file and
the reason. This package imports no heavy library at import time: laspy and pye57
are imported inside their readers.
"""

from __future__ import annotations

from .probe import ScanInfo, probe_scan
from .read import cap_points, read_scan
from .writers import write_ply, write_views_e57

__all__ = ["ScanInfo", "cap_points", "probe_scan", "read_scan", "write_ply", "write_views_e57"]
