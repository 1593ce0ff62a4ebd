- id: jacob-check
  name: jacob check
  description: Check URDF / xacro robot descriptions and their Jacobians with jacob.
  entry: jacob check
  args: [--format, concise]
  language: python
  files: \.(urdf|xacro)$
  types: [file]
  require_serial: false
