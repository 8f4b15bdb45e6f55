"""The defender models PLAY offers (plain data: the page's first requests read the labels
without importing numpy or the simulator)."""

#: name -> (label, RolloutConfig changes, moves)
DEFENDERS = {
    "simulator": ("the simulator's defender: intercepts the ball's path seen 2 cycles late, "
                  "kicks when kickable, tackles at p >= 0.8", {}, True),
    "chaser": ("chaser-like: intercepts with no delay, tackles at p >= 0.5",
               {"reaction_delay": 0, "tackle_threshold": 0.5}, True),
    "standing": ("standing: never moves, kicks when kickable, tackles at p >= 0.8", {}, False),
}
