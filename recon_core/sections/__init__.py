"""Sections of a mesh as ordered polylines, and what shipyards make of them
(DESIGN §1, the paper's "traditional modeling": point → line → surface).

    section      the Section result type
    chain        mesh ∩ level set → segments keyed by edge → ordered polylines
    planar       stations, waterlines, buttocks, general planes
    cylindrical  r = const about an axis; unrolling into the expanded (r θ, x) plane
    blade        blade-section parameters (chord, pitch, rake, skew, thickness, camber)
    propeller    sections per blade and the per-r/R table (median over blades)
    curves       gap-free LE-first loops and their B-spline curves (skinning route)
    offsets      offsets table CSV, body plan DXF / PNG
    export       sections as JSON / CSV
"""

from .blade import BladeSectionParams, blade_parameters, design_mid_chord
from .curves import blade_loops, fit_blade_section_curves, section_loop, section_loop_3d
from .cylindrical import cylindrical_section, cylindrical_sections, polar_coordinates, unroll, wrap
from .export import read_sections_json, write_sections_csv, write_sections_json
from .offsets import (
    OffsetsTable,
    half_breadths,
    offsets_table,
    read_offsets_csv,
    write_body_plan_dxf,
    write_body_plan_png,
    write_offsets_csv,
)
from .planar import buttocks, plane_sections, section_offsets, stations, waterlines
from .propeller import BladeTable, blade_offsets, blade_table, split_by_blade, write_blade_table_csv
from .section import Section

__all__ = [
    "BladeSectionParams", "BladeTable", "OffsetsTable", "Section", "blade_loops", "blade_offsets",
    "blade_parameters", "blade_table", "buttocks", "cylindrical_section",
    "cylindrical_sections", "design_mid_chord", "fit_blade_section_curves", "half_breadths",
    "offsets_table", "plane_sections", "polar_coordinates", "read_offsets_csv",
    "read_sections_json", "section_loop", "section_loop_3d", "section_offsets",
    "split_by_blade", "stations", "unroll", "waterlines", "wrap", "write_blade_table_csv",
    "write_body_plan_dxf", "write_body_plan_png", "write_offsets_csv", "write_sections_csv",
    "write_sections_json",
]
