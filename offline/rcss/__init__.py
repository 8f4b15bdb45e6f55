"""The real rcssserver 19: built from source (``python -m offline.rcss build``, see
:mod:`offline.rcss.build`) and started on loopback for tests and trials
(:mod:`offline.rcss.server`)."""
