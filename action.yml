# jacob as a GitHub Action: `uses: OWNER/jacob@v1`. Installs jacob from this action's own
# checkout into a virtualenv, runs `jacob check` once with annotations (--format github), a
# Markdown step summary and, when `sarif` is set, a SARIF report uploaded to code scanning
# (the job then needs `permissions: security-events: write`). Inputs reach the scripts through
# environment variables only, never pasted into them.
name: jacob check
description: Check URDF/xacro robot descriptions and their Jacobians; annotations, step summary, SARIF.
author: the jacob developers
branding:
  icon: check-circle
  color: blue

inputs:
  paths:
    description: >-
      Files, directories or globs to check, separated by spaces (quote a path that holds one).
      Empty: the robots listed in [tool.jacob] or jacob.toml.
    required: false
    default: ""
  args:
    description: More arguments for `jacob check`, e.g. `--fail-on warning --select J1,J2`.
    required: false
    default: ""
  sarif:
    description: >-
      Write a SARIF report to this path and upload it to code scanning (empty: no SARIF).
    required: false
    default: ""
  python:
    description: The Python interpreter that makes jacob's virtualenv (3.10 or newer).
    required: false
    default: python3

outputs:
  exit-code:
    description: jacob's exit code (0 clean, 1 findings, 2 input or usage error, 3 internal).
    value: ${{ steps.check.outputs.exit-code }}
  sarif:
    description: The SARIF report's path, when one was written.
    value: ${{ steps.check.outputs.sarif }}

runs:
  using: composite
  steps:
    - name: Install jacob
      shell: bash
      env:
        JACOB_PYTHON: ${{ inputs.python }}
        JACOB_SOURCE: ${{ github.action_path }}
      run: |
        set -euo pipefail
        venv="${RUNNER_TEMP:-${TMPDIR:-/tmp}}/jacob-venv"
        "$JACOB_PYTHON" -m venv "$venv"
        "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "$JACOB_SOURCE"
        echo "$venv/bin" >> "$GITHUB_PATH"

    - name: Run jacob check
      id: check
      shell: bash
      env:
        INPUT_PATHS: ${{ inputs.paths }}
        INPUT_ARGS: ${{ inputs.args }}
        INPUT_SARIF: ${{ inputs.sarif }}
        JACOB_SOURCE: ${{ github.action_path }}
      run: |
        set -euo pipefail
        split() {  # shell-like words (quotes honoured, nothing expanded), NUL-separated
          python -c 'import shlex, sys; sys.stdout.write("".join(w + "\0" for w in shlex.split(sys.argv[1])))' "$1"
        }
        mapfile -d '' paths < <(split "$INPUT_PATHS")
        mapfile -d '' args < <(split "$INPUT_ARGS")
        summary="${RUNNER_TEMP:-${TMPDIR:-/tmp}}/jacob-summary.md"
        rm -f "$summary"
        reports=(--output-format "markdown:$summary")
        if [ -n "$INPUT_SARIF" ]; then
          reports+=(--output-format "sarif:$INPUT_SARIF")
        fi
        echo "::add-matcher::$JACOB_SOURCE/.github/jacob-problem-matcher.json"
        code=0  # GitHub runs bash with -e: keep going after findings, to summarise them
        jacob check "${paths[@]}" --format github "${reports[@]}" "${args[@]}" || code=$?
        echo "::remove-matcher owner=jacob::"
        if [ -s "$summary" ]; then
          cat "$summary" >> "$GITHUB_STEP_SUMMARY"
        else
          printf '## jacob check did not finish (exit %s)\n\nSee the step log.\n' "$code" >> "$GITHUB_STEP_SUMMARY"
        fi
        echo "exit-code=$code" >> "$GITHUB_OUTPUT"
        if [ -n "$INPUT_SARIF" ] && [ -s "$INPUT_SARIF" ]; then
          echo "sarif=$INPUT_SARIF" >> "$GITHUB_OUTPUT"
        fi
        exit "$code"

    - name: Upload SARIF to code scanning
      if: ${{ !cancelled() && steps.check.outputs.sarif != '' }}
      uses: github/codeql-action/upload-sarif@v3
      with:
        sarif_file: ${{ steps.check.outputs.sarif }}
        category: jacob
