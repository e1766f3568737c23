"""The service's copy of the stage list agrees with the pipeline's."""

from recon_core.pipeline import STAGES as CORE_STAGES
from services.jobs import STAGES


def test_stage_list_agrees_with_pipeline() -> None:
    assert STAGES == CORE_STAGES
