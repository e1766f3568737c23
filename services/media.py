"""Media types of the artifacts, and which files of a workspace are artifacts.

The rules are the pipeline's (:mod:`recon_core.pipeline.artifacts`, pure Python): the
service lists and serves exactly the files the stages call artifacts.
"""

from __future__ import annotations

from recon_core.pipeline.artifacts import (
    ARTIFACT_DIRS,
    MEDIA_TYPES,
    NOT_ARTIFACTS,
    artifact_paths,
    is_artifact,
    media_type,
)

list_artifact_files = artifact_paths

__all__ = ["ARTIFACT_DIRS", "MEDIA_TYPES", "NOT_ARTIFACTS", "is_artifact", "list_artifact_files",
           "media_type"]
