# seatpan as a headless DDS service. Build from the repository root:
#   docker build -f docker/Dockerfile -t seatpan .
# Both stages start from debian:bookworm-slim so that the runtime libraries are exactly the versions the
# binaries were built against. docker/test-image builds this same file with podman on machines without a
# Docker engine (it tags a debootstrapped bookworm under that name). Deployment: docs/deploy.md.

# ---- build: Debian -dev packages, Release build of the three binaries only (tests run on the host) ----
FROM debian:bookworm-slim AS build
ARG DEBIAN_FRONTEND=noninteractive
COPY docker/apt-build.txt /tmp/apt-build.txt
RUN apt-get update \
 && sed 's/#.*//' /tmp/apt-build.txt | xargs apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# .dockerignore keeps tests, docs, benchmarks and build trees out, so only source edits rebuild.
COPY . .
# `cmake --install` puts the three programs in /opt/seatpan/bin and the spine data in
# /opt/seatpan/share/seatpan/data, where an installed program looks for it (next to its bin/); the runtime
# stage copies that tree unchanged. A ccache cache mount (BuildKit / podman) survives between builds:
# after a source change only the changed translation units are compiled again, which keeps CI's image
# build short.
RUN --mount=type=cache,target=/ccache,id=seatpan-ccache \
    export CCACHE_DIR=/ccache CCACHE_MAXSIZE=2G \
 && cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/opt/seatpan \
          -DSEATPAN_BUILD_TESTS=OFF -DSEATPAN_BUILD_BENCH=OFF \
          -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
 && cmake --build /build -j"$(nproc)" \
 && ccache --show-stats \
 && cmake --install /build --prefix /opt/seatpan --strip \
 && test -x /opt/seatpan/bin/seatpan-service && test -x /opt/seatpan/bin/seatpan-request \
 && test -x /opt/seatpan/bin/seatpan && test -f /opt/seatpan/share/seatpan/data/anatomy.json

# ---- runtime: shared libraries only, non-root ----
FROM debian:bookworm-slim
ARG DEBIAN_FRONTEND=noninteractive
COPY docker/apt-runtime.txt /tmp/apt-runtime.txt
RUN apt-get update \
 && sed 's/#.*//' /tmp/apt-runtime.txt | xargs apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /tmp/apt-runtime.txt \
 && useradd --system --uid 10001 --user-group --home-dir /var/lib/seatpan --create-home \
            --shell /usr/sbin/nologin seatpan
COPY docker/cyclonedds/ /etc/seatpan/cyclonedds/
COPY --from=build /opt/seatpan/ /opt/seatpan/
COPY docker/seatpan-entrypoint docker/seatpan-healthcheck /opt/seatpan/bin/

# Configuration is environment + mounted files only (docs/deploy.md): the service reads its SEATPAN_*
# variables itself, as on any host. XDG_STATE_HOME=/var/lib puts the default result store (the XDG
# state directory's seatpan/seatpan-results.sqlite) in /var/lib/seatpan, the volume. The loopback DDS
# config is the default because it never multicasts on a network nobody chose; network.xml and
# unicast.xml are the alternatives for DDS peers on other hosts.
ENV PATH=/opt/seatpan/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    SEATPAN_DATA_DIR=/opt/seatpan/share/seatpan/data \
    XDG_STATE_HOME=/var/lib \
    CYCLONEDDS_URI=file:///etc/seatpan/cyclonedds/loopback.xml
WORKDIR /var/lib/seatpan
USER seatpan:seatpan

# Healthy = the service process runs and its DDS participant is bound on its domain (the script explains).
HEALTHCHECK --interval=15s --timeout=5s --start-period=30s --retries=3 CMD ["seatpan-healthcheck"]
# The service stops taking requests, cancels running jobs and exits 0 on SIGTERM, well inside the 10 s
# default grace period of docker/podman stop. Exec form, and the entrypoint script execs the service, so
# the service is PID 1 and gets the signal itself. Arguments after the image name go to seatpan-service.
STOPSIGNAL SIGTERM
ENTRYPOINT ["seatpan-entrypoint"]
