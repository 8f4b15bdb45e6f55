"""The online player: rcssserver 19 connection, protocol, world model, physics, skills."""
