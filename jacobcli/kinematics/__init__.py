"""kinematics layer of jacob."""
