"""jacob: a command-line URDF Jacobian inspector and checker built on Pinocchio."""

__version__ = "0.1.0"
