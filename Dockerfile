# syntax=docker/dockerfile:1
# One image definition, two targets:
#   docker build --target api    -t hullscan-api .     FastAPI; no geometry stack (no Open3D)
#   docker build --target worker -t hullscan-worker .  Celery worker with recon_core's stack
FROM python:3.11-slim AS base
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1
WORKDIR /app
RUN useradd --create-home --uid 10001 hullscan
COPY pyproject.toml README.md alembic.ini report.schema.json ./
COPY recon_core ./recon_core
COPY services ./services
COPY api ./api
COPY worker ./worker
COPY hullscan ./hullscan

FROM base AS api
# The API probes scan headers (recon_core.io.probe_scan): numpy, laspy/lazrs, pye57;
# it never imports Open3D, OpenCASCADE or SciPy.
RUN pip install ".[service]" "laspy>=2.5" "lazrs>=0.6" "pye57>=0.4"
USER hullscan
EXPOSE 8000
HEALTHCHECK --interval=10s --timeout=5s --retries=5 \
  CMD python -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=4)"
CMD ["python", "-m", "api", "--host", "0.0.0.0", "--port", "8000"]

FROM base AS worker
# Open3D needs these at import time.
RUN apt-get update -q && apt-get install -y -q --no-install-recommends \
      libgl1 libgomp1 libusb-1.0-0 && rm -rf /var/lib/apt/lists/*
RUN pip install ".[service,core]"
RUN mkdir -p /cache && chown hullscan /cache
USER hullscan
ENV HULLSCAN_WORKER_CACHE_DIR=/cache
HEALTHCHECK --interval=30s --timeout=15s --retries=3 \
  CMD celery -A worker.app inspect ping -d "celery@$HOSTNAME" --timeout 10 || exit 1
CMD ["python", "-m", "worker"]
