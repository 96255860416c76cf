# railwear scale-out deployment: one PostgreSQL, one API node, any number of workers.
#   docker compose -f docker/compose.yaml up --build --scale worker=3
#   docker compose -f docker/compose.yaml up --scale worker=5 -d   # rescale while running
#   docker compose -f docker/compose.yaml down                     # volumes kept (-v drops them)
# Then: http://127.0.0.1:8080/healthz, /v1/jobs, /metrics (the API node). Each worker container
# computes RAILWEAR_CONCURRENCY jobs at once: scale the workers up to the cores of the host.
#
# The database password defaults to "railwear". Override it in the shell or in docker/.env
# (URL-safe characters only: it is also part of RAILWEAR_DB):
#   RAILWEAR_PG_PASSWORD=$(openssl rand -hex 16) docker compose -f docker/compose.yaml up --build
# Authentication is off unless RAILWEAR_API_TOKEN is set in the shell (or in docker/.env):
#   RAILWEAR_API_TOKEN=$(openssl rand -hex 32) docker compose -f docker/compose.yaml up --build
# RAILWEAR_PROTECT_READS=true then also guards the reads.
#
# Every railwear process uses the same RAILWEAR_LEASE_SECS. Single machine without a database
# server: `docker run -p 127.0.0.1:8080:8080 -v railwear-data:/data railwear` (SQLite on /data).
name: railwear
services:
  postgres:
    image: postgres:15
    environment:
      - POSTGRES_USER=railwear
      - POSTGRES_PASSWORD=${RAILWEAR_PG_PASSWORD:-railwear}
      - POSTGRES_DB=railwear
    volumes:
      - railwear-pg:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U railwear -d railwear"]
      interval: 5s
      timeout: 5s
      retries: 10
      start_period: 10s
    restart: unless-stopped

  # The API node: HTTP API, dashboard and SSE streams; computes nothing (RAILWEAR_WORKERS=0).
  api:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: railwear:latest
    command: ["serve"]
    ports:
      - "127.0.0.1:8080:8080"
    environment:
      - RAILWEAR_DB=postgres://railwear:${RAILWEAR_PG_PASSWORD:-railwear}@postgres:5432/railwear
      - RAILWEAR_BIND=0.0.0.0:8080
      - RAILWEAR_WORKERS=0
      - RAILWEAR_LEASE_SECS=30
      - RAILWEAR_GRACE_SECS=20
      - RAILWEAR_LOG_FORMAT=json
      # Passed through from the shell only when set there (unset: not in the container).
      - RAILWEAR_API_TOKEN
      - RAILWEAR_PROTECT_READS
    # The image's HEALTHCHECK probes /healthz on the RAILWEAR_BIND port (8080).
    depends_on:
      postgres:
        condition: service_healthy
    # Longer than RAILWEAR_GRACE_SECS, so a stop lets the server drain.
    stop_grace_period: 30s
    restart: unless-stopped

  # Workers: claim queued jobs from PostgreSQL and compute them. No published port and no
  # container_name, so `--scale worker=N` starts N of them.
  worker:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: railwear:latest
    command: ["worker"]
    environment:
      - RAILWEAR_DB=postgres://railwear:${RAILWEAR_PG_PASSWORD:-railwear}@postgres:5432/railwear
      - RAILWEAR_CONCURRENCY=1
      - RAILWEAR_HEALTH_BIND=0.0.0.0:9090
      - RAILWEAR_LEASE_SECS=30
      - RAILWEAR_GRACE_SECS=20
      - RAILWEAR_LOG_FORMAT=json
    # Replaces the image's probe (which follows RAILWEAR_BIND, unused by a worker): the health
    # port answers /readyz with 200 while the database answers and every worker slot runs.
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:9090/readyz"]
      interval: 30s
      timeout: 5s
      retries: 3
      start_period: 30s
    depends_on:
      postgres:
        condition: service_healthy
    # Longer than RAILWEAR_GRACE_SECS: a stop lets the running iteration finish and hands the
    # job back to the queue.
    stop_grace_period: 30s
    restart: unless-stopped

volumes:
  railwear-pg:
