"""Ingest parameters: how uploaded scan files are read (``recon_core.io.read_scan``).

Only pydantic here (the API imports it for ``/v1/options``).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class IngestParams(BaseModel):
    """Reading scans into Views.

    ``unit`` is the length unit of the job's files: "auto" keeps each format's
    default (metres for E57 and LAS/LAZ, or the unit a LAS header declares;
    millimetres for PLY, PCD and text); any other value overrides it for every file.

    ``max_points_per_view`` caps each view. We reject by default (``oversize =
    "error"``: the header is probed before the points are read, so the job fails
    fast with ``scan_unreadable`` naming the file and its count) rather than thin
    silently; ``oversize = "subsample"`` keeps every k-th point in file order
    (k = ceil(N / cap)), deterministic and scan-line preserving, and records k in
    the view's ``meta["subsample_stride"]``.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    unit: Literal["auto", "mm", "cm", "m", "in", "ft"] = Field(
        "auto", description="length unit of the input files; 'auto' = each format's default"
    )
    max_points_per_view: int = Field(
        5_000_000,
        ge=1_000,
        le=200_000_000,
        description="points per view (count); larger views are refused or thinned",
    )
    oversize: Literal["error", "subsample"] = Field(
        "error", description="what to do with a view over max_points_per_view"
    )

    def read_unit(self) -> str | None:
        """The ``unit=`` argument for read_scan (None for 'auto')."""
        return None if self.unit == "auto" else self.unit
