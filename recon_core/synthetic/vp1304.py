"""Reader of the PFF 2.0 propeller file of the PPTC model propeller VP1304 (SVA Potsdam).

``shared/data/propeller_pptc_vp1304/case2_PPTC.PFF`` (see its SOURCE.md) is a text
file with CRLF line ends. Lines starting with ``*`` are labels; the line after a label
holds its values:

* ``PropDiameter / HubDiameter / Scale / ExpArRatio / BladeM``
* ``No.Blades / Material / No.Radii / No.CordPart / Orientation``
* per radius: ``r/R / r / CordLength``; ``Pitch / DistLeaEdge / MaxCamber / MaxThick /
  Rake``; ``Station / Dist.SucS / Dist.PressS`` followed by No.CordPart rows
* the boss block: ``BossLength / BossLeSuccS / BossLePresS`` (and diameters).

All lengths are millimetres. The PFF carries skew in the leading-edge offsets
(DistLeaEdge, the distance of the leading edge from the reference line along the
nose–tail line), so the design's ``skew_deg`` is zero. Rake is used as given, as an
axial shift along +x (downstream). Orientation 1 is read as right-handed, which is what
the particulars sheet (geo.txt) states for VP1304. The file's Scale (1.0 here) is
recorded nowhere else and not applied.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import ParameterError, ScanReadError
from .propeller import PropellerDesign


def _values(path: Path, lines: list[str], i: int, n: int, what: str) -> list[float]:
    """The first n numbers of the first non-label line after line i."""
    j = i + 1
    while j < len(lines) and (not lines[j].strip() or lines[j].lstrip().startswith("*")):
        j += 1
    if j >= len(lines):
        raise ScanReadError(str(path), f"no values after the {what!r} label (line {i + 1})")
    toks = lines[j].split()
    try:
        vals = [float(t) for t in toks[:n]]
    except ValueError as exc:
        raise ScanReadError(str(path), f"line {j + 1}: bad number for {what!r}: {exc}") from exc
    if len(vals) < n:
        raise ScanReadError(str(path), f"line {j + 1}: expected {n} values for {what!r}")
    return vals


def read_pff(path: str | Path) -> dict:
    """Parse a PFF 2.0 file into a dict of header values and per-radius arrays."""
    path = Path(path)
    try:
        text = path.read_bytes().decode("latin-1")
    except FileNotFoundError as exc:
        raise ScanReadError(str(path), "file not found") from exc
    except OSError as exc:
        raise ScanReadError(str(path), f"cannot read: {exc}") from exc
    if "PFF" not in text[:200]:
        raise ScanReadError(str(path), "not a PFF file (no 'PFF' in its first line)")
    lines = text.splitlines()
    out: dict = {"sections": []}
    n_chord = None
    for i, line in enumerate(lines):
        s = line.strip()
        if not s.startswith("*"):
            continue
        low = s.lower()
        if "propdiameter" in low:
            out["diameter"], out["hub_diameter"], out["scale"] = _values(path, lines, i, 3, "PropDiameter")
        elif "no.blades" in low:
            z, _, nr, nc, orient = _values(path, lines, i, 5, "No.Blades")
            out["blade_count"], out["n_radii"], out["orientation"] = int(z), int(nr), int(orient)
            n_chord = int(nc)
        elif "r/r" in low and "cordlength" in low:
            x, r, c = _values(path, lines, i, 3, "r/R")
            out["sections"].append({"x": x, "r": r, "chord": c})
        elif "pitch" in low and "distleaedge" in low:
            if not out["sections"]:
                raise ScanReadError(str(path), f"line {i + 1}: Pitch block before any r/R block")
            p, le, f, t, rake = _values(path, lines, i, 5, "Pitch")
            out["sections"][-1].update(pitch=p, le=le, camber=f, thickness=t, rake=rake)
        elif "station" in low and "dist.sucs" in low:
            if n_chord is None or not out["sections"]:
                raise ScanReadError(str(path), f"line {i + 1}: offsets before the header / r/R")
            rows = lines[i + 1:i + 1 + n_chord]
            try:
                arr = np.array([[float(t) for t in r.split()[:3]] for r in rows], dtype=np.float64)
            except ValueError as exc:
                raise ScanReadError(str(path), f"offsets after line {i + 1}: {exc}") from exc
            if arr.shape != (n_chord, 3):
                raise ScanReadError(
                    str(path), f"offsets after line {i + 1}: expected {n_chord} rows of 3 numbers"
                )
            out["sections"][-1]["offsets"] = arr
        elif "bosslength" in low:
            out["hub_length"] = _values(path, lines, i, 1, "BossLength")[0]
    for key in ("diameter", "hub_diameter", "blade_count", "n_radii", "hub_length"):
        if key not in out:
            raise ScanReadError(str(path), f"missing {key!r} in the PFF")
    secs = out["sections"]
    if len(secs) != out["n_radii"]:
        raise ScanReadError(str(path), f"{len(secs)} radius blocks, header says {out['n_radii']}")
    for k, sec in enumerate(secs):
        missing = {"pitch", "offsets"} - set(sec)
        if missing:
            raise ScanReadError(str(path), f"radius block {k} lacks {sorted(missing)}")
        if abs(sec["r"] - sec["x"] * 0.5 * out["diameter"]) > 1e-3:
            raise ScanReadError(str(path), f"radius block {k}: r = {sec['r']} != r/R * D/2")
    return out


def vp1304_design(pff_path: str | Path) -> PropellerDesign:
    """The VP1304 (or any PFF 2.0) blade as a :class:`PropellerDesign`.

    12 radii r/R 0.3 ... 1.0, D = 250 mm, hub 75 mm x 63.75 mm, Z = 5, offsets
    (43 stations per radius) in ``section_offsets``, skew carried by ``le_offset_mm``.

    Raises:
        ScanReadError: unreadable or malformed file (names the file and the line).
    """
    pff = read_pff(pff_path)
    secs = pff["sections"]

    def col(key: str) -> np.ndarray:
        return np.array([s[key] for s in secs], dtype=np.float64)

    try:
        return PropellerDesign(
            diameter_mm=pff["diameter"],
            hub_diameter_mm=pff["hub_diameter"],
            hub_length_mm=pff["hub_length"],
            blade_count=pff["blade_count"],
            r_over_R=col("x"),
            chord_mm=col("chord"),
            pitch_mm=col("pitch"),
            skew_deg=np.zeros(len(secs)),
            rake_mm=col("rake"),
            max_thickness_mm=col("thickness"),
            max_camber_mm=col("camber"),
            le_offset_mm=col("le"),
            section_offsets=tuple((s["offsets"][:, 0], s["offsets"][:, 1], s["offsets"][:, 2])
                                  for s in secs),
            right_handed=pff.get("orientation", 1) == 1,
        )
    except ParameterError as exc:
        raise ScanReadError(str(pff_path), f"inconsistent design: {exc}") from exc
