# The team against rcssserver 19 built from its source archive (target rcssserver of the
# Dockerfile; the archive comes from ../shared/vendor, the build context "vendor"):
#
#   docker compose -f docker/compose.yaml up
#
# RCSSSERVER_IMAGE names the server image compose builds (or, already built, uses).
# The server runs in auto mode (kick-off and end by itself), real time, no logs;
# `build-plans` (profile "build") evolves a library into ./out:
#
#   docker compose -f docker/compose.yaml --profile build run --rm build-plans
services:
  rcssserver:
    image: ${RCSSSERVER_IMAGE:-rcss-dribble-rcssserver:19.0.0}
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: rcssserver
      additional_contexts:
        vendor: ../../shared/vendor
      args:
        RCSSSERVER_ARCHIVE: rcssserver-19.0.0.tar.gz
    command: ["server::auto_mode=true", "server::synch_mode=false", "server::text_logging=false",
              "server::game_logging=false", "server::keepaway_logging=false", "CSVSaver::save=false"]
  team:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: team
    environment:
      RCSS_HOST: rcssserver
      RCSS_PORT: "6000"
      RCSS_TEAM: ${RCSS_TEAM:-Dribblers}
    depends_on:
      - rcssserver
  build-plans:
    profiles: ["build"]
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: build-plans
    volumes:
      - ../out:/out
