"""Computations behind each subcommand: typed results, no printing."""
