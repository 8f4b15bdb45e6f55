"""Dribble courses the defender cannot win: the opponent-aware half of the dribble executor.

While the defender threatens the ball, the plan still says where to go and how (its body
direction, acceleration and ball direction at the dribbler), but a one-cycle look-ahead cannot
tell a kick the defender will intercept from one it will not. Here, as in HELIOS base's
``ShortDribbleGenerator`` (helios-base ``src/player/planner/short_dribble_generator.cpp``), a
*course* is one of

- a kick now, then ``n_turn`` turns and ``n_dash`` full-power dashes along a direction theta,
  the kick sending the ball to where the dribbler will be after ``T = 1 + n_turn + n_dash``
  cycles, ``trap_distance`` off its body at the plan's ball direction;
- no kick: full-power dashes along the body or v19 side dashes (at the dash direction's
  power rate) that meet the ball on its own path within the kickable area (how a dribble
  keeps the ball between kicks).

A course is *safe* when at every cycle t = 1..T of the ball's path the defender needs more
than ``t + min_margin - 1`` cycles to have that ball in reach (`DuelPlanner.defender_cycles`):
from its inertia point at t (``PlayerObject::inertiaPoint``), the earlier of a kick (the ball
within its kickable area in any direction; turns only when it must move towards it) and a
tackle (the ball within ``defender_reach`` straight ahead: the tackle's p >= 0.5 distance,
tackle_dist * 0.5^(1/tackle_exponent) = 1.78 m by default, after facing it; or, with
``tackle_area``, without turning where its p >= 0.5 area already covers the ball, up to
1.11 m to the side of its body axis, after dashes along it), turns taking
180 deg / (1 + inertia_moment * speed) a cycle at its decaying speed beyond
``defender_turn``, dashes from `reach_table`, ``safety_buffer`` taken off every distance, and
the cycles it is still frozen after a tackle (seen by its tackle marker) added; a ball within its
kickable area is in its reach at once even while it is frozen (``frozen_feet``: the duel is lost
once the defender has the ball within its kickable distance).

Of the safe courses the cheapest against the plan is kept: (direction error / dir_tolerance)^2
+ w_speed * ((course speed - accel * speed_max) / speed_max)^2 + w_margin * (cycles of slack
short of margin_goal)^2. With none safe the dribbler *holds* the ball (librcsc
``Body_HoldBall``) while the defender closes in (``hold_closing``): a kick that leaves it
within its own kickable area next cycle, out of the defender's next-cycle reach, the one
farthest from it; otherwise, or with no hold, the valid course of the largest slack (the
plan's choice among equal slack).

In the cycle the defender tackles (the ball kickable for us and where it tackles at p >= 0.5)
the *tackle counter* (`counter`) decides instead: the server adds our kick to the tackle's push,
so the kick is chosen for both outcomes at once, the tackle missing (our kick alone) and
touching (our kick plus its push, which it mostly cancels), the tackler frozen either way.

Everything is vectorised over states (B,) x courses (K,) x path cycles (T,); `decide_batch`
and the single-state `decide` run the same arrays (B = 1). Field frame, metres, m/cycle,
radians.

The package: `params` (DuelParams), `reach` (the defender's reach), `courses` (course
generation and the first command), `hold` (hold kicks), `counter` (the tackle counter),
`planner` (DuelPlanner: the tables and the choice).
"""
from __future__ import annotations

from agent.skills.duel.courses import Courses
from agent.skills.duel.params import DuelParams
from agent.skills.duel.planner import DuelPlanner

__all__ = ["Courses", "DuelParams", "DuelPlanner"]
