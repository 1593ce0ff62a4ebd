"""numerics layer of jacob."""
