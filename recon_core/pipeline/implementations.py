"""Imports every stage module so that each registers its phases (see `stages`)."""

from . import ingest  # noqa: F401
