# The team against an rcssserver 19 whose image you name (rcssserver is not built here):
#
#   RCSSSERVER_IMAGE=my-registry/rcssserver:19.0.0 docker compose -f docker/compose.yaml up
#
# The server image must run rcssserver on its default ports (6000 player, 6001 trainer).
# `build-plans` (profile "build") evolves a library into ./out:
#
#   docker compose -f docker/compose.yaml --profile build run --rm build-plans
services:
  rcssserver:
    image: ${RCSSSERVER_IMAGE:?set RCSSSERVER_IMAGE to an rcssserver 19 image}
    command: ["rcssserver", "server::auto_mode=true", "server::synch_mode=false"]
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
