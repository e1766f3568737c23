"""FitParams: defaults, ranges, and that the defaults are the functions' defaults."""

import inspect

import pytest
from pydantic import ValidationError

from recon_core.fitting import fit_curve, fit_surface, skin_sections
from recon_core.params.fitting import CurveFitParams, FitParams, SurfaceFitParams


def test_defaults_match_the_algorithms():
    p = FitParams()
    c = inspect.signature(fit_curve).parameters
    for name in ("degree", "tol_mm", "tol_measure", "max_ctrl", "fixed_ends", "param_correction",
                 "newton_steps", "max_iterations", "smoothing"):
        assert getattr(p.curve, name) == c[name].default, name
    s = inspect.signature(fit_surface).parameters
    for name in ("degree_u", "degree_v", "max_ctrl_u", "max_ctrl_v", "tol_mm", "tol_measure",
                 "min_cell_points", "smoothing", "param_correction", "gn_steps", "max_iterations",
                 "periodic_u", "significance"):
        assert getattr(p.surface, name) == s[name].default, name
    assert p.surface.n_ctrl_u_init == s["n_ctrl_u"].default
    k = inspect.signature(skin_sections).parameters
    for name in ("degree_v", "n_ctrl_v", "fixed_ends", "projection_steps"):
        assert getattr(p.skin, name) == k[name].default, name


def test_ranges_and_unknown_keys_are_refused():
    with pytest.raises(ValidationError):
        CurveFitParams(tol_mm=0)
    with pytest.raises(ValidationError):
        SurfaceFitParams(smoothing=-1)
    with pytest.raises(ValidationError):
        SurfaceFitParams(n_ctrl_u_init=80, max_ctrl_u=60)
    with pytest.raises(ValidationError):
        FitParams(curve={"n_ctrl_init": 50, "max_ctrl": 10})
    with pytest.raises(ValidationError):
        FitParams(surfce={})
    p = FitParams.model_validate({"surface": {"tol_mm": 0.2, "base": "cylinder"}})
    assert p.surface.tol_mm == 0.2 and p.model_dump()["surface"]["base"] == "cylinder"
