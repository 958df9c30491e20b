"""Closed-loop episodes: the agents (thin shells over :mod:`planning.stack`), the episode
runner, its metrics, recordings and videos."""
