"""cli layer of jacob."""
