"""matplotlib figures (Agg backend) from results, never from a solver."""
