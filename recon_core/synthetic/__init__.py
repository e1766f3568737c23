"""Scan simulator: analytic and designed test objects, and a ray-cast laser scanner.

Objects (all millimetres):

* the Wigley hull (:mod:`.hull`): analytic half-breadth, mesh, implicit surface;
* propellers (:mod:`.propeller`, :mod:`.blade`, :mod:`.vp1304`): a design table
  (parametric default or the PPTC VP1304 PFF file), its exact blade sections and mesh;
* third-party meshes (:func:`load_mesh`: OBJ / STL hulls and propellers).

Scanning: :func:`simulate_scans` casts one structured view per station
(:mod:`.scanner`); :mod:`.setups` gives stations round each object; :func:`write_scans`
writes the views as PLY / E57 through :mod:`recon_core.io`.

Typical use::

    V, F, stations = hull_scan_setup(n_views=5)
    scans = simulate_scans(V, F, stations, points_per_view=100_000, seed=1,
                           surface=WigleySurface())
    p_world = transform_points(scans[0].T_world_view, scans[0].view.points)
"""

from .blade import blade_section_3d, blade_sections, propeller_mesh
from .checks import overlap_matrix
from .hull import WigleySurface, wigley_half_breadth, wigley_hull_mesh
from .meshes import load_mesh
from .propeller import PropellerDesign, a08_meanline, default_propeller, naca66_thickness
from .scanner import SimulatedScan, simulate_scans
from .setups import hull_scan_setup, mesh_scan_setup, propeller_scan_setup, ring_stations
from .vp1304 import read_pff, vp1304_design
from .writers import write_scans

__all__ = [
    "PropellerDesign",
    "SimulatedScan",
    "WigleySurface",
    "a08_meanline",
    "blade_section_3d",
    "blade_sections",
    "default_propeller",
    "hull_scan_setup",
    "load_mesh",
    "mesh_scan_setup",
    "naca66_thickness",
    "overlap_matrix",
    "propeller_mesh",
    "propeller_scan_setup",
    "read_pff",
    "ring_stations",
    "simulate_scans",
    "vp1304_design",
    "wigley_half_breadth",
    "wigley_hull_mesh",
    "write_scans",
]
