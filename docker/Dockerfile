# railwear service image. Build from the repository root:
#   docker compose -f docker/compose.yaml up --build
#   docker build -f docker/Dockerfile -t railwear .
# tests/docker.rs keeps this file true to the README (build command), the router
# (HEALTHCHECK path) and the flags (RAILWEAR_* variables).

# --- Build: the pinned toolchain runs the README's build command.
FROM rust:1.95-bookworm AS build
WORKDIR /src
COPY . .
RUN cargo build --release --locked

# --- Runtime: a slim Debian with the binary, an unprivileged user and the database on /data.
FROM debian:bookworm-slim AS runtime
RUN apt-get update \
    && apt-get install -y --no-install-recommends ca-certificates curl \
    && rm -rf /var/lib/apt/lists/*
RUN groupadd --system --gid 10001 railwear \
    && useradd --system --uid 10001 --gid railwear --home-dir /data --no-create-home \
       --shell /usr/sbin/nologin railwear \
    && mkdir -p /data \
    && chown railwear:railwear /data
COPY --from=build /src/target/release/railwear /usr/local/bin/railwear
ENV RAILWEAR_DB=sqlite:///data/railwear.db \
    RAILWEAR_BIND=0.0.0.0:8080
VOLUME ["/data"]
EXPOSE 8080
USER railwear:railwear
WORKDIR /data
# The liveness probe; the port follows RAILWEAR_BIND.
HEALTHCHECK --interval=30s --timeout=5s --start-period=30s --retries=3 \
    CMD curl -fsS "http://127.0.0.1:${RAILWEAR_BIND##*:}/healthz" || exit 1
# SIGTERM (docker stop) lets running iterations finish within --grace-secs.
STOPSIGNAL SIGTERM
ENTRYPOINT ["railwear"]
CMD ["serve"]
