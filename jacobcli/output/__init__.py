"""output layer of jacob."""
