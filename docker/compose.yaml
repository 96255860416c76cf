# railwear service: docker compose -f docker/compose.yaml up --build
# Then: http://127.0.0.1:8080/healthz, /v1/jobs, /metrics.
#
# Authentication is off unless RAILWEAR_API_TOKEN is set in the shell (or in docker/.env):
#   RAILWEAR_API_TOKEN=$(openssl rand -hex 32) docker compose -f docker/compose.yaml up --build
# RAILWEAR_PROTECT_READS=true then also guards the reads.
name: railwear
services:
  railwear:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: railwear:latest
    ports:
      - "127.0.0.1:8080:8080"
    environment:
      - RAILWEAR_DB=sqlite:///data/railwear.db
      - RAILWEAR_BIND=0.0.0.0:8080
      - RAILWEAR_WORKERS=1
      - RAILWEAR_LOG_FORMAT=json
      - RAILWEAR_GRACE_SECS=20
      # Passed through from the shell only when set there (unset: not in the container).
      - RAILWEAR_API_TOKEN
      - RAILWEAR_PROTECT_READS
    volumes:
      - railwear-data:/data
    # Longer than RAILWEAR_GRACE_SECS, so a stop lets the running iteration finish.
    stop_grace_period: 30s
    restart: unless-stopped
volumes:
  railwear-data:
