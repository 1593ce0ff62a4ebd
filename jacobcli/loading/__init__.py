"""loading layer of jacob."""
