"""The Celery worker: one task per stage, one per unit, one per webhook attempt.

Holds no HTTP state; shares :mod:`services` (settings, database, storage, step
transitions) with the API and runs ``recon_core.pipeline``'s phases.
"""
