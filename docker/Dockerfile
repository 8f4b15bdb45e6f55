# The player team (default target) and the offline plan build (target build-plans).
#
#   docker build -f docker/Dockerfile -t rcss-dribble .
#   docker run --rm --network host -e RCSS_HOST=127.0.0.1 rcss-dribble        # a team of 11
#   docker build -f docker/Dockerfile --target build-plans -t rcss-dribble-build .
#   docker run --rm -v "$PWD/out:/out" rcss-dribble-build                      # /out/library.yaml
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
