"""The HTTP API (FastAPI). Never imports Open3D or the worker: jobs are queued by
task name through :mod:`services.queue`."""
