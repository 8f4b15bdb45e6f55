"""The GA with the rollout fitness improves the seed plan's simulated dribbles."""
from __future__ import annotations

import numpy as np

import plans
from agent.skills.dribble import DribbleSkill
from offline import ga
from offline.simulate import Simulator, genome_tables, make_rollout_fitness, paper_starts


def success_rate(genome: np.ndarray, obstacle) -> float:
    seed = plans.seed_plan()
    sim = Simulator(DribbleSkill(plans.PlanLibrary([obstacle], [seed])))
    res = sim.run(obstacle, paper_starts(), genome_tables(genome[None]))
    return float(res.success.mean())


def test_evolved_plans_beat_the_seed_on_simulated_success():
    seed = plans.seed_plan()
    genome = np.stack([seed.accel, seed.body_dir, seed.ball_dir], axis=1)
    cfg = ga.GAConfig(population_size=16, generations=12)
    gains = []
    for i, obstacle in enumerate([(-30.0, 0.0), (15.0, 14.0)]):
        fit = make_rollout_fitness(seed.positions, obstacle, cycles=60)
        res = ga.evolve(genome, fit, cfg, rng=i)
        assert res.best_fitness > fit(genome[None])[0]
        gains.append(success_rate(res.best_genome, obstacle) - success_rate(genome, obstacle))
    assert min(gains) >= 0.0 and max(gains) > 0.0, gains
