"""Benchmark of the offline GA: one generation (population 50, `paper` fitness, Table I).

Run: /work/venv/bin/python tests/bench/bench_ga.py [--generations N]

Targets: one generation below 2 ms; at least 20x faster per generation than DEAP running the
same operators (roulette wheel into a 0.6 * P mating pool, weighted-mean crossover eqs. 2-3
with probability 0.8, eq. 4 mutation of every individual with the truncated GRN, truncation to
the best P) on the same `paper` fitness. DEAP is the 'bench' extra; without it that part is
skipped with a message. DEAP individuals are numpy arrays, and its mutation draws its GRN with
numpy per individual (faster than DEAP's per-gene mutGaussian), so the comparison is generous
to DEAP: what remains is its per-individual Python loop and per-individual fitness calls.
"""
from __future__ import annotations

import argparse
import random
import time

import numpy as np

import plans
from offline import ga
from offline.fitness import PaperFitness


def stats_ms(samples_ns: list[int]) -> tuple[float, float]:
    a = np.array(samples_ns, dtype=float) / 1e6
    return float(np.median(a)), float(np.percentile(a, 99))


def bench_ours(seed: np.ndarray, fitness, generations: int) -> list[int]:
    cfg = ga.GAConfig(population_size=50)
    rng = np.random.default_rng(0)
    pop = ga.initial_population(seed, rng, cfg)
    fit = fitness(pop)
    order = ga.truncate(fit, 50)
    pop, fit = pop[order], fit[order]
    for _ in range(50):                                   # warm up
        pop, fit, _n = ga.step(pop, fit, fitness, rng, cfg)
    times = []
    for _ in range(generations):
        t = time.perf_counter_ns()
        pop, fit, _n = ga.step(pop, fit, fitness, rng, cfg)
        times.append(time.perf_counter_ns() - t)
    return times


def bench_deap(seed: np.ndarray, fitness, generations: int) -> list[int] | None:
    try:
        from deap import base, creator, tools
    except ImportError:
        print("DEAP is not installed (pip install deap, the 'bench' extra): comparison skipped")
        return None
    random.seed(0)
    nrng = np.random.default_rng(0)
    if not hasattr(creator, "FitnessMax"):
        creator.create("FitnessMax", base.Fitness, weights=(1.0,))
        creator.create("Individual", np.ndarray, fitness=creator.FitnessMax)
    lower, upper = ga.LOWER, ga.UPPER
    coef = ga.PARAM_MAX * 4.0 / 100.0

    def evaluate(ind):
        return (float(fitness(np.asarray(ind)[None])[0]),)

    def mate(a, b):
        w1, w2 = random.uniform(0.8, 1.2), random.uniform(0.8, 1.2)
        c1 = creator.Individual((w1 * a + w2 * b) / (w1 + w2))
        c2 = creator.Individual((w2 * a + w1 * b) / (w1 + w2))
        return c1, c2

    def mutate(ind):
        z = nrng.normal(0.0, 0.5, size=ind.shape)
        out = np.abs(z) > 1
        while out.any():
            z[out] = nrng.normal(0.0, 0.5, size=int(out.sum()))
            out = np.abs(z) > 1
        ind[:] = np.clip(ind + z * coef, lower, upper)
        if ind.fitness.valid:
            del ind.fitness.values
        return ind

    def clone(ind):
        c = creator.Individual(np.array(ind))
        if ind.fitness.valid:
            c.fitness.values = ind.fitness.values
        return c

    tb = base.Toolbox()
    tb.register("evaluate", evaluate)
    tb.register("mate", mate)
    tb.register("mutate", mutate)
    tb.register("select", tools.selRoulette)
    tb.register("clone", clone)

    pop = []
    for g in ga.initial_population(seed, nrng, ga.GAConfig()):
        ind = creator.Individual(g)
        ind.fitness.values = tb.evaluate(ind)
        pop.append(ind)

    def generation(pop):
        pool = [tb.clone(i) for i in tb.select(pop, 30)]
        random.shuffle(pool)
        offspring = []
        for a, b in zip(pool[::2], pool[1::2]):
            if random.random() < 0.8:
                offspring.extend(tb.mate(a, b))
        mutants = [tb.mutate(tb.clone(i)) for i in pop + offspring]
        new = offspring + mutants
        for ind, fv in zip(new, map(tb.evaluate, new)):
            ind.fitness.values = fv
        return tools.selBest(pop + new, 50)

    for _ in range(5):
        pop = generation(pop)
    times = []
    for _ in range(generations):
        t = time.perf_counter_ns()
        pop = generation(pop)
        times.append(time.perf_counter_ns() - t)
    return times


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--generations", type=int, default=2000, help="timed generations (ours)")
    ap.add_argument("--deap-generations", type=int, default=200, help="timed generations (DEAP)")
    args = ap.parse_args()
    seed_plan = plans.seed_plan()
    seed = seed_plan.values()
    fitness = PaperFitness(seed_plan.positions)
    n = len(seed)
    print(f"seed plan: {n} nodes; population 50; paper fitness; Table I operators (roulette)")

    pop = ga.initial_population(seed, np.random.default_rng(1), ga.GAConfig())
    batch = np.concatenate([pop, pop])                    # ~ the 100 evaluations of a generation
    t = []
    for _ in range(2000):
        t0 = time.perf_counter_ns()
        fitness(batch)
        t.append(time.perf_counter_ns() - t0)
    med, p99 = stats_ms(t)
    print(f"paper fitness, 100 genomes:     median {med * 1e3:7.1f} us   p99 {p99 * 1e3:7.1f} us")

    ours = bench_ours(seed, fitness, args.generations)
    med, p99 = stats_ms(ours)
    verdict = "OK" if med < 2.0 else "MISSED"
    print(f"one generation (ours):          median {med:7.3f} ms   p99 {p99:7.3f} ms   "
          f"target < 2 ms: {verdict}")

    t0 = time.perf_counter()
    ga.evolve(seed, fitness, ga.GAConfig(), rng=0)
    print(f"one cell, 1000 generations:     {time.perf_counter() - t0:7.2f} s")

    deap = bench_deap(seed, fitness, args.deap_generations)
    if deap is not None:
        dmed, dp99 = stats_ms(deap)
        ratio = dmed / med
        verdict = "OK" if ratio >= 20 else "MISSED"
        print(f"one generation (DEAP 1.4, same operators): median {dmed:7.3f} ms   p99 {dp99:7.3f} ms")
        print(f"speed-up per generation (median DEAP / median ours): {ratio:.1f}x   "
              f"target >= 20x: {verdict}")


if __name__ == "__main__":
    main()
