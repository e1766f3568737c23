"""The one exception tree of recon_core.

::

    ReconError                     base of everything the library raises on purpose
    ├── ScanReadError              a scan file cannot be read: names the file and the reason
    ├── ParameterError             a parameter is out of range or inconsistent
    ├── RegistrationError          views cannot be brought into one frame at all
    ├── MeshingError               no usable mesh (too few points, memory limit, ...)
    │   └── ResourceLimitError     the requested work would not fit the machine
    ├── FittingError               a curve or surface fit is impossible (too few points, ...)
    ├── ExportError                a CAD / mesh file could not be written or read back
    └── CancelledError             the caller's progress callback asked us to stop

The service maps these at its edge: ScanReadError and ParameterError to HTTP 422
(job error codes ``scan_unreadable`` / ``invalid_parameters``), the rest to a failed
job with the class name as the error code. Third-party errors (Open3D, laspy, pye57,
OpenCASCADE) are caught where they are called and re-raised as one of these.
"""

from __future__ import annotations


class ReconError(Exception):
    """Base class; ``code`` is a stable snake_case identifier for job error codes."""

    code = "recon_error"


class ScanReadError(ReconError):
    """A scan file cannot be read. ``str(err)`` is ``"<file name>: <reason>"``."""

    code = "scan_unreadable"

    def __init__(self, path: str, reason: str) -> None:
        self.path = str(path)
        self.reason = reason
        super().__init__(f"{self.path}: {reason}")


class ParameterError(ReconError):
    code = "invalid_parameters"


class RegistrationError(ReconError):
    code = "registration_failed"


class MeshingError(ReconError):
    code = "meshing_failed"


class ResourceLimitError(MeshingError):
    code = "resource_limit"


class FittingError(ReconError):
    code = "fitting_failed"


class ExportError(ReconError):
    code = "export_failed"


class CancelledError(ReconError):
    code = "cancelled"
