"""Spikes out of a dense structured view before it is thinned for registration.

Voxel thinning keeps an isolated return (a mixed pixel, a spike off the surface) as a
whole point of the pyramid, while a surface voxel averages all the returns in it. In a
view of N returns thinned to about M fine points (``RegistrationParams.fine_points``)
one isolated return therefore weighs about N / M surface returns. Measured against the
true meshes with 1 % of outliers: at 100 k returns (simulated hull) 3.6-5.2 % of the fine
level is off the surface, which the robust ICP tolerates; at 1 M returns (simulated
propeller) 26-32 % of the fine level and 59-69 % of the coarse one, where the FPFH
features are computed, and such views did not register.

On a structured view the scan lines exist, so the paper's chord test
(:func:`recon_core.filtering.remove_chord_noise`, rows then columns, ε estimated from
the view's own chord heights) removes them in the view's own frame, before anything
else: 98 % of the injected spikes at 0.8-1.6 % of the surface returns on the 1 M
propeller views, 1.6-1.9 s per view. ``RegistrationParams.despike`` "auto" does this for
structured views of at least ``despike_ratio`` x ``fine_points`` returns; "always"
also builds lines by slicing for an unstructured view (about 10 s per 1 M points).
The points removed here are not removed from the scan: the filtering stage decides what
the merged cloud keeps.
"""

from __future__ import annotations

from dataclasses import replace

from ..filtering.chain import view_line_sets
from ..filtering.chord import remove_chord_noise
from ..params.filtering import FilterParams
from ..params.registration import RegistrationParams
from ..types import View
from .parallel import map_ordered
from .results import ViewRegistration

#: rounds of the chord test (the filtering stage's default). One round removes the same
#: share of the spikes (98 %) in 1.0 s instead of 1.6-1.9 s per 1 M view, and 0.02 % fewer
#: surface returns; but on the 6-station 1 M propeller (seed 0) that small difference
#: turned a right merge (0.16 mm) into a wrong one (254 mm; the free-space check now
#: reports such a merge half failed): the layout is that fragile, the rounds are kept
ROUNDS = 3


def wants_despike(view: View, params: RegistrationParams) -> bool:
    """Whether :func:`despike` runs on ``view`` before it is prepared (module docstring)."""
    if params.despike == "never":
        return False
    if params.despike == "always":
        return True
    return view.is_structured and len(view) >= params.despike_ratio * params.fine_points


def despike(view: View) -> tuple[View, int]:
    """The view without the returns the chord test marks as spikes, and their count."""
    lines = view_line_sets(view, FilterParams())
    keep, _ = remove_chord_noise(view.points, lines, max_iterations=ROUNDS)
    return view.subset(keep), int(keep.size - keep.sum())


def despike_views(views: list[View], params: RegistrationParams) -> list[tuple[View, int]]:
    """Each view despiked where :func:`wants_despike` says so (else as it is, 0), on
    ``params.threads`` threads. The voxel sizes are then chosen on what is left: with
    the spikes in, the occupied-voxel count that sets them is inflated (on a 6-station
    1 M propeller, voxels chosen with the spikes in gave a wrong merge, without them
    0.16 mm)."""
    return list(map_ordered(lambda v: despike(v) if wants_despike(v, params) else (v, 0),
                            views, params.threads))


def with_despiked(results: tuple[ViewRegistration, ...], counts: list[int]
                  ) -> tuple[ViewRegistration, ...]:
    """The view results with :attr:`ViewRegistration.despiked` filled in."""
    return tuple(replace(r, despiked=int(n)) for r, n in zip(results, counts, strict=True))
