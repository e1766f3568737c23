"""``hullscan.client``: the HTTP API from Python (httpx): resumable uploads, jobs with
an idempotency key, waiting on the event stream with a progress callback, resumable
downloads checked against their sha256. Results are frozen dataclasses."""

from .client import Client
from .errors import ApiError, ClientError, TransferError, WaitTimeout
from .resume import ResumeStore
from .sse import parse_sse
from .transfer import file_sha256
from .types import ArtifactInfo, JobEvent, JobInfo, JobProgress, StageInfo, UploadInfo

__all__ = [
    "ApiError", "ArtifactInfo", "Client", "ClientError", "JobEvent", "JobInfo", "JobProgress",
    "ResumeStore", "StageInfo", "TransferError", "UploadInfo", "WaitTimeout", "file_sha256",
    "parse_sse",
]
