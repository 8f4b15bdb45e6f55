"""Dribble trials on a running rcssserver 19 (the trial loops: `offline.real_trials`), by job:
:mod:`offline.real.rules` (what a trial observes and how it is judged, the duel set of issue
13), :mod:`offline.real.players` (our held trial players, in processes or threads) and
:mod:`offline.real.sides` (the trainer, the dribbler and the defender connected to a server)."""
