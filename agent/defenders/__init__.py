"""Reference defenders for real-server trials (see `agent.defenders.chaser`)."""
