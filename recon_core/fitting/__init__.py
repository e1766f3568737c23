"""B-spline fitting: section curves, skinned surfaces, least-squares surfaces.

The traditional route of the method (DESIGN §1, point → line → surface) and the
direct one, each refined by knot insertion until a stated tolerance is met:

    parametrize   centripetal / chord parameters (NURBS Book eq. 9.5-9.6); base
                  plane (PCA), cylinder, or surface for scattered points
    knots         averaging knots (eq. 9.8, 9.68-9.69), periodic knots, knot
                  insertion (A5.1), span splitting
    design        sparse design matrices, AᵀA assembled per knot cell, thin-plate
                  energy, the banded SPD solve
    project       vectorised evaluation; Newton / Gauss-Newton point projection
    curve         fit_curve, fit_curves_common (one knot vector for many sections)
    skinning      skin_sections (NURBS Book §10.3)
    surface       fit_surface, fit_surface_uv (Weiss et al. 2002)

Results: :class:`CurveFit`, :class:`SurfaceFit` (geomdl object + arrays + figures).
"""

from .curve import evaluate_curve, fit_curve, fit_curves_common
from .parametrize import (
    BaseParams,
    CylinderBase,
    PlaneBase,
    centripetal_params,
    chord_params,
    fit_cylinder,
    fit_plane,
    parametrize_on_base,
)
from .project import project_to_curve, project_to_surface
from .results import CurveFit, SurfaceFit
from .skinning import skin_sections
from .surface import fit_surface, fit_surface_uv

__all__ = [
    "BaseParams", "CurveFit", "CylinderBase", "PlaneBase", "SurfaceFit", "centripetal_params",
    "chord_params", "evaluate_curve", "fit_curve", "fit_curves_common", "fit_cylinder",
    "fit_plane", "fit_surface", "fit_surface_uv", "parametrize_on_base", "project_to_curve",
    "project_to_surface", "skin_sections",
]
