# The production layout: API, scalable workers, Redis, PostgreSQL and MinIO.
#   HULLSCAN_SECRET_KEY=... docker compose up -d --scale worker=4
#   docker compose exec api python -c "from services.keys import create_key; print(create_key('acme'))"
name: hullscan

x-hullscan-env: &hullscan-env
  HULLSCAN_PROFILE: production
  HULLSCAN_DATABASE_URL: postgresql+psycopg2://hullscan:${POSTGRES_PASSWORD:-hullscan}@postgres:5432/hullscan
  HULLSCAN_BROKER_URL: redis://redis:6379/0
  HULLSCAN_STORAGE: s3
  HULLSCAN_S3_ENDPOINT_URL: http://minio:9000
  HULLSCAN_S3_BUCKET: hullscan
  HULLSCAN_S3_ACCESS_KEY_ID: ${MINIO_ROOT_USER:-hullscan}
  HULLSCAN_S3_SECRET_ACCESS_KEY: ${MINIO_ROOT_PASSWORD:-hullscan-minio-secret}
  HULLSCAN_SECRET_KEY: ${HULLSCAN_SECRET_KEY:?set HULLSCAN_SECRET_KEY}

services:
  api:
    build: {context: ., target: api}
    image: hullscan-api:latest
    environment: *hullscan-env
    ports:
      - "8000:8000"
    depends_on:
      postgres: {condition: service_healthy}
      redis: {condition: service_healthy}
      minio: {condition: service_healthy}
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=4)"]
      interval: 10s
      timeout: 5s
      retries: 5
      start_period: 20s
    restart: unless-stopped

  worker:
    build: {context: ., target: worker}
    image: hullscan-worker:latest
    environment:
      <<: *hullscan-env
      HULLSCAN_WORKER_CACHE_DIR: /cache
    command: ["python", "-m", "worker", "--concurrency=2"]
    volumes:
      - worker-cache:/cache
    depends_on:
      postgres: {condition: service_healthy}
      redis: {condition: service_healthy}
      minio: {condition: service_healthy}
      api: {condition: service_healthy}
    healthcheck:
      test: ["CMD-SHELL", "celery -A worker.app inspect ping -d celery@$$HOSTNAME --timeout 10 || exit 1"]
      interval: 30s
      timeout: 15s
      retries: 3
      start_period: 30s
    deploy:
      replicas: 2
    stop_grace_period: 2m
    restart: unless-stopped

  redis:
    image: redis:7-alpine
    command: ["redis-server", "--appendonly", "yes"]
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  postgres:
    image: postgres:16-alpine
    environment:
      POSTGRES_USER: hullscan
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:-hullscan}
      POSTGRES_DB: hullscan
    volumes:
      - pg-data:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U hullscan -d hullscan"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  minio:
    image: minio/minio:latest
    command: ["server", "/data", "--console-address", ":9001"]
    environment:
      MINIO_ROOT_USER: ${MINIO_ROOT_USER:-hullscan}
      MINIO_ROOT_PASSWORD: ${MINIO_ROOT_PASSWORD:-hullscan-minio-secret}
    ports:
      - "9001:9001"
    volumes:
      - minio-data:/data
    healthcheck:
      test: ["CMD", "mc", "ready", "local"]
      interval: 5s
      timeout: 5s
      retries: 10
    restart: unless-stopped

volumes:
  pg-data:
  redis-data:
  minio-data:
  worker-cache:
