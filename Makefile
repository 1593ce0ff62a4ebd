# jacob developer tasks. `make install` then `make test` is all a fresh machine needs.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
SAMPLE ?= sample_urdfs/arm7.urdf

LOWEST_VENV ?= .venv-lowest
LOWEST_BIN := $(LOWEST_VENV)/bin

.PHONY: install browser demo test test-fast test-blas test-lowest bench-smoke lint format typecheck bench docs clean

# An editable install leaves jacobcli uncompiled; compileall writes the bytecode once, so that
# start-up stays fast even where PYTHONDONTWRITEBYTECODE keeps Python from caching it.
install:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip
	$(BIN)/python -m pip install -e ".[test]"
	$(BIN)/python -m compileall -q jacobcli

# The browser tests (tests/test_report_browser.py) need Debian's Chromium at /usr/bin/chromium:
# installed here where apt-get exists and it is missing (idempotent; CI runs it as root).
browser:
	@if [ -x /usr/bin/chromium ]; then \
		echo "chromium: $$(/usr/bin/chromium --version 2>/dev/null)"; \
	elif command -v apt-get >/dev/null 2>&1; then \
		DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
		DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium; \
	else \
		echo "chromium is missing and apt-get is not available: the browser tests will fail"; \
	fi

demo:
	$(BIN)/jacob check $(SAMPLE)

# The suite runs with one BLAS thread and OpenBLAS's own core detection (no OPENBLAS_CORETYPE),
# as CI does; test-blas re-runs the numerics tests with two threads, so that results depending
# on the BLAS thread count show up. CI prints the ten slowest tests (--durations).
SUITE_ENV := env -u OPENBLAS_CORETYPE OPENBLAS_NUM_THREADS=1

test:
	$(SUITE_ENV) $(BIN)/python -m pytest -q --durations=10

test-fast:
	$(SUITE_ENV) $(BIN)/python -m pytest -q -m "not slow"

test-blas:
	env -u OPENBLAS_CORETYPE OPENBLAS_NUM_THREADS=2 $(BIN)/python -m pytest -q -p no:cacheprovider \
		tests/test_numerics_linalg.py tests/test_numerics_dls.py tests/test_numerics_tasks.py \
		tests/test_numerics_statics.py tests/test_rank_directions.py

# The declared dependency floors, tested: a second virtualenv with every runtime dependency at
# exactly its floor (.ci/lowest_constraints.py; the lowest-direct resolution), jacob installed
# from this checkout as a user (or the GitHub Action) installs it, not editable, then the whole
# suite against that install (-P: the installed jacobcli, not the source tree). About 3-10 min
# of installing and 5-10 min of tests on 2 cores.
test-lowest:
	rm -rf $(LOWEST_VENV)
	$(PYTHON) -m venv $(LOWEST_VENV)
	$(LOWEST_BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python .ci/lowest_constraints.py pyproject.toml > $(LOWEST_VENV)/constraints.txt
	$(LOWEST_BIN)/python -m pip install --quiet -c $(LOWEST_VENV)/constraints.txt ".[test]"
	$(LOWEST_BIN)/python -m pip check
	$(LOWEST_BIN)/python -m pip list | grep -iE '^(pin|yourdfpy|xacro|numpy|typer|rich|lxml) '
	$(SUITE_ENV) $(LOWEST_BIN)/python -P -m pytest -q -p no:cacheprovider

# The documentation site into site/ (offline; tests/test_docs.py builds it with --strict).
docs:
	$(BIN)/python -m mkdocs build --strict --site-dir site

lint:
	$(BIN)/ruff check jacobcli tests
	$(BIN)/ruff format --check jacobcli tests

format:
	$(BIN)/ruff format jacobcli tests
	$(BIN)/ruff check --fix jacobcli tests

typecheck:
	$(BIN)/mypy jacobcli

# Timings against their anchors, measured side by side (docs/performance.md); never fails.
bench:
	$(BIN)/python -m compileall -q jacobcli
	$(BIN)/python bench/run.py

# The benchmarks still run (quick mode, no time asserted): the tests marked bench, which
# make test skips.
bench-smoke:
	$(SUITE_ENV) $(BIN)/python -m pytest -q -p no:cacheprovider -m bench

clean:
	rm -rf $(VENV) $(LOWEST_VENV) site build dist *.egg-info .pytest_cache .mypy_cache .ruff_cache
