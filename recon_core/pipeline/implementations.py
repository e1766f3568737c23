"""Imports every stage module so that each registers its phases (see `stages`)."""

from . import deviation, export, filter, fit, ingest, mesh, register, report  # noqa: F401
