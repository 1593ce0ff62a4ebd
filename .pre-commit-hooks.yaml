# pre-commit names every changed file: --force-exclude applies the configured `exclude` to them,
# --skip-non-robots skips (and counts) macro libraries, include fragments and SRDF instead of
# reporting J004, and `--` ends the options so a file named `-x.urdf` is a file. If you override
# `args`, keep `--` last.
- id: jacob-check
  name: jacob check
  description: Check URDF / xacro robot descriptions and their Jacobians with jacob.
  entry: jacob check --force-exclude --skip-non-robots
  args: [--format, concise, --]
  language: python
  files: (?i)\.(urdf|xacro)$
  types: [file]
  require_serial: false
