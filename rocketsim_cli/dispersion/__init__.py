"""Monte Carlo dispersion (thesis chapter 7): sampling, executors, statistics."""
