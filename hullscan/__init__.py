"""hullscan: the command line (`hullscan ...`) and the Python HTTP client (`hullscan.client`)."""

__version__ = "0.1.0"
