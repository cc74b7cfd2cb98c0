"""Analysis: metrics of simulated runs, claims, and analysis experiment kinds (fixed points, ...)."""
