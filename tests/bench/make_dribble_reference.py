"""Freeze the dribble skill's decisions on 500 random states: tests/data/dribble_reference.npz.

Run once, from the repository root, with the code whose behaviour is to be kept:
``python tests/bench/make_dribble_reference.py``. `tests/test_dribble_speedpath.py` then checks
that optimised code still decides the same. Regenerate it only when the skill's behaviour is
meant to change (new scoring logic), never to make a performance change pass. Everything the decisions depend on is stored with
them, so later changes elsewhere do not invalidate the file: the ``DribbleParams`` values (as
JSON), the plan libraries (node positions, obstacle positions, node values) and the states.
Server parameters are the rcssserver 19 defaults; player types are ``TRANSCRIPT_PLAYER_TYPES``
(stored by index).

Configurations ("cases"), each on all 500 states through `DribbleSkill.decide_batch`:

- ``seed``: the seed plan alone, default player type, method ``idw``;
- ``library``: a 3 x 3 library of random plans on the seed nodes, ``idw``;
- ``bary``: that library, ``barycentric``;
- ``hetero``: that library, player type 5, a random effort per state;
- ``tables``: per-state node tables (``tables`` / ``table_index``) drawn from the library.

and the wire commands of `DribbleSkill.decide` (single state) for the first 150 states of the
``seed`` and ``library`` cases and, with ``DribbleState.player_type`` = type 5, ``hetero``.
"""
from __future__ import annotations

import dataclasses
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
OUT = os.path.join(ROOT, "tests", "data", "dribble_reference.npz")
N_STATES = 500
N_SINGLE = 150
HETERO_TYPE = 5


def random_states(n: int, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """Varied dribble states (field frame): ball at the feet, near, away, on the player,
    near the lines; body about +x (half of them) or anywhere; low and full stamina; fast and
    slow players; obstacles near and far."""
    me = rng.uniform([-50.0, -32.0], [50.0, 32.0], (n, 2))
    reach = rng.choice([0.3, 0.9, 1.2, 2.5], n)[:, None]
    ball = me + rng.uniform(-1.0, 1.0, (n, 2)) * reach
    ball[:10] = me[:10]                                   # ball on the player (collision)
    ball[10:20] = me[10:20] + rng.uniform(-0.38, 0.38, (10, 2))   # overlapping the body
    obstacle = me + rng.uniform([-3.0, -8.0], [12.0, 8.0], (n, 2))
    obstacle[20:40] = me[20:40] + rng.uniform(-1.5, 1.5, (20, 2))  # very close
    return {
        "self_pos": me,
        "self_vel": rng.uniform(-0.5, 0.7, (n, 2)),
        "body_dir": rng.uniform(-np.pi, np.pi, n) * rng.choice([0.1, 1.0], n),
        "stamina": np.where(rng.random(n) < 0.2, rng.uniform(0.0, 3000.0, n), 8000.0),
        "ball_pos": ball,
        "ball_vel": rng.uniform(-1.2, 1.2, (n, 2)) * rng.choice([0.0, 0.3, 1.0], n)[:, None],
        "obstacle_pos": obstacle,
        "obstacle_vel": rng.uniform(-0.4, 0.4, (n, 2)),
    }


def random_library_values(n_nodes: int, k: int, rng: np.random.Generator) -> np.ndarray:
    """(k, n_nodes, 3) node values in the Table I ranges: accel, body_dir, ball_dir."""
    h = np.pi / 2
    return np.stack([rng.uniform(0.0, 1.0, (k, n_nodes)), rng.uniform(-h, h, (k, n_nodes)),
                     rng.uniform(-h, h, (k, n_nodes))], axis=-1)


def main() -> None:
    import plans
    from agent.params import TRANSCRIPT_PLAYER_TYPES
    from agent.skills.dribble import DribbleBatch, DribbleParams, DribbleSkill, DribbleState

    rng = np.random.default_rng(20240601)
    seed = plans.seed_plan()
    nodes = np.array(seed.positions)
    seed_values = np.stack([seed.accel, seed.body_dir, seed.ball_dir], axis=-1)[None]  # (1, n, 3)
    gx, gy = np.meshgrid([-30.0, 0.0, 30.0], [-20.0, 0.0, 20.0], indexing="ij")
    lib_obstacles = np.stack([gx.ravel(), gy.ravel()], axis=1)
    lib_values = random_library_values(len(nodes), len(lib_obstacles), rng)
    st = random_states(N_STATES, rng)
    effort = rng.uniform(0.5, 1.0, N_STATES)
    table_index = rng.integers(0, len(lib_obstacles), N_STATES)

    params = DribbleParams()
    params_json = json.dumps(dataclasses.asdict(params))

    def library(obstacles, values):
        ps = [plans.TrajectoryPlan(nodes, v[:, 0], v[:, 1], v[:, 2]) for v in values]
        return plans.PlanLibrary(obstacles, ps, {"source": "dribble reference"})

    seed_lib = library(np.zeros((1, 2)), seed_values)
    lib = library(lib_obstacles, lib_values)
    bary = dataclasses.replace(params, method="barycentric")
    batch = DribbleBatch(**{k: v.copy() for k, v in st.items()})
    hetero = TRANSCRIPT_PLAYER_TYPES[HETERO_TYPE]
    tables = np.stack([p.node_table() for p in lib.plans])
    cases = {
        "seed": lambda: DribbleSkill(seed_lib, params).decide_batch(batch),
        "library": lambda: DribbleSkill(lib, params).decide_batch(batch),
        "bary": lambda: DribbleSkill(lib, bary).decide_batch(batch),
        "hetero": lambda: DribbleSkill(lib, params).decide_batch(batch, player_type=hetero,
                                                                  effort=effort),
        "tables": lambda: DribbleSkill(lib, params).decide_batch(batch, tables=tables,
                                                                 table_index=table_index),
    }
    out: dict[str, np.ndarray] = {f"state_{k}": v for k, v in st.items()}
    out.update(params_json=np.array(params_json), nodes=nodes, seed_values=seed_values,
               lib_obstacles=lib_obstacles, lib_values=lib_values, effort=effort,
               table_index=table_index, hetero_type=np.array(HETERO_TYPE))
    for name, run in cases.items():
        d = run()
        for f in dataclasses.fields(d):
            out[f"{name}_{f.name}"] = np.asarray(getattr(d, f.name))

    def states(ptype=None):
        return [DribbleState(st["self_pos"][i], st["self_vel"][i], float(st["body_dir"][i]),
                             float(st["stamina"][i]), st["ball_pos"][i], st["ball_vel"][i],
                             st["obstacle_pos"][i], st["obstacle_vel"][i], ptype)
                for i in range(N_SINGLE)]

    for name, skill, ptype in (("seed", DribbleSkill(seed_lib, params), None),
                               ("library", DribbleSkill(lib, params), None),
                               ("hetero", DribbleSkill(lib, params), hetero)):
        out[f"single_{name}"] = np.array([skill.decide(s).to_wire() for s in states(ptype)])
    np.savez_compressed(OUT, **out)
    print(f"wrote {OUT}: {len(cases)} cases x {N_STATES} states, "
          f"{3 * N_SINGLE} single decisions", file=sys.stderr)


if __name__ == "__main__":
    main()
