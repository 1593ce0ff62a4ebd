# jacob's documentation site: `make docs` (or `mkdocs build --strict`); tests/test_docs.py builds
# it in the suite. Offline by construction: no web fonts, no plugin that fetches anything.
site_name: jacob
site_description: URDF Jacobian inspector and CI checker built on Pinocchio
docs_dir: docs
strict: true
validation:            # under --strict each of these fails the build
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
exclude_docs: |
  /hooks/
  /make_screenshots.py

theme:
  name: material
  font: false          # system fonts: Material would link Google Fonts otherwise
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: indigo
      toggle: { icon: material/brightness-7, name: Dark mode }
    - scheme: slate
      primary: indigo
      toggle: { icon: material/brightness-4, name: Light mode }

hooks:
  - docs/hooks/jacob_docs.py

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            filters: ["!^_"]
            heading_level: 3

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight:
      anchor_linenums: false
  - pymdownx.inlinehilite
  - pymdownx.superfences
  - pymdownx.tabbed:
      alternate_style: true

nav:
  - Home: index.md
  - Commands:
      - commands/index.md
      - jacob inspect: commands/inspect.md
      - jacob svd: commands/svd.md
      - jacob ik-step: commands/ik-step.md
      - jacob torque: commands/torque.md
      - jacob fd-check: commands/fd-check.md
      - jacob compare: commands/compare.md
      - jacob diff: commands/diff.md
      - jacob report: commands/report.md
      - jacob check: commands/check.md
      - jacob rule: commands/rule.md
      - jacob schema: commands/schema.md
      - jacob expand: commands/expand.md
  - Rules:
      - rules/index.md
  - Guides:
      - Configuration: configuration.md
      - CI integration: ci.md
      - The HTML report: html-report.md
      - Python API: python-api.md
  - Reference:
      - Conventions: conventions.md
      - Output formats: formats.md
      - Exit codes: exit-codes.md
      - JSON schemas: json-schemas.md
      - Security model: security.md
      - Performance: performance.md
      - Development: development.md
