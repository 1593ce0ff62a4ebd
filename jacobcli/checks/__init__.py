"""checks layer of jacob."""
