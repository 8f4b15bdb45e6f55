# The player team (default target), the offline plan build (target build-plans) and rcssserver 19
# built from its source archive (targets rcssserver-build, rcssserver).
#
#   docker build -f docker/Dockerfile -t rcss-dribble .
#   docker run --rm --network host -e RCSS_HOST=127.0.0.1 rcss-dribble        # a team of 11
#   docker build -f docker/Dockerfile --target build-plans -t rcss-dribble-build .
#   docker run --rm -v "$PWD/out:/out" rcss-dribble-build                      # /out/library.yaml
#   docker build -f docker/Dockerfile --target rcssserver \
#       --build-context vendor=../shared/vendor -t rcss-dribble-rcssserver .     # the server
#
# The server stage takes its source from the build context named "vendor" (a folder holding
# RCSSSERVER_ARCHIVE, default rcssserver-19.0.0.tar.gz; compose.yaml names ../shared/vendor), or
# downloads RCSSSERVER_URL when that build argument is set (then any folder will do as "vendor").
# Its steps are those of `python -m offline.rcss build` (offline/rcss/build.py:
# DEBIAN_BUILD_DEPS, rcssserver_cmake_args); tests/test_docker.py checks they agree.
# No loopback shim here: inside a container network the server's ports are the container's.
FROM python:3.11-slim AS base
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1
WORKDIR /app
COPY pyproject.toml README.md ./
COPY plans ./plans
COPY agent ./agent
COPY offline ./offline
RUN pip install --no-cache-dir .

FROM base AS build-plans
VOLUME ["/out"]
ENTRYPOINT ["python", "-m", "offline.build_plans", "--out", "/out/library.yaml"]

FROM base AS team
# host, port and team name come from RCSS_HOST, RCSS_PORT and RCSS_TEAM (see agent.team)
ENV RCSS_HOST=rcssserver RCSS_PORT=6000 RCSS_TEAM=Dribblers
ENTRYPOINT ["python", "-m", "agent.team"]

FROM debian:bookworm-slim AS rcssserver-build
ARG RCSSSERVER_ARCHIVE=rcssserver-19.0.0.tar.gz
ARG RCSSSERVER_URL=
RUN apt-get update \
 && apt-get install -y --no-install-recommends g++ make cmake flex libfl-dev bison libboost-dev libboost-system-dev libboost-filesystem-dev zlib1g-dev ca-certificates curl \
 && rm -rf /var/lib/apt/lists/*
COPY --from=vendor . /vendor/
RUN set -eu; \
    if [ -n "$RCSSSERVER_URL" ]; then curl -fsSL "$RCSSSERVER_URL" -o /tmp/rcssserver.tar.gz; \
    else cp "/vendor/$RCSSSERVER_ARCHIVE" /tmp/rcssserver.tar.gz; fi; \
    mkdir -p /src && tar xzf /tmp/rcssserver.tar.gz -C /src --strip-components=1; \
    cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/opt/rcssserver -DCMAKE_INSTALL_RPATH=/opt/rcssserver/lib; \
    cmake --build /build --parallel "$(nproc)"; \
    cmake --install /build; \
    test -x /opt/rcssserver/bin/rcssserver

FROM debian:bookworm-slim AS rcssserver
RUN apt-get update && apt-get install -y --no-install-recommends zlib1g && rm -rf /var/lib/apt/lists/*
COPY --from=rcssserver-build /opt/rcssserver /opt/rcssserver
RUN useradd --create-home rcss
USER rcss
ENV PATH=/opt/rcssserver/bin:$PATH RCSS_CONF_DIR=/home/rcss/.rcssserver
WORKDIR /home/rcss
EXPOSE 6000/udp 6001/udp 6002/udp
ENTRYPOINT ["rcssserver"]
CMD ["server::auto_mode=true", "server::synch_mode=false", "server::text_logging=false", "server::game_logging=false", "server::keepaway_logging=false", "CSVSaver::save=false"]
