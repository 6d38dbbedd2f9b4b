"""Planners of one HorizonProblem: the GBMPS heuristics (paper 3)."""
