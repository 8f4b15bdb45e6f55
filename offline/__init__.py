"""The offline stage: simulator rollouts, fitness, the genetic algorithm, plan building."""
