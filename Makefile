# jacob developer tasks. `make install` then `make test` is all a fresh machine needs.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
SAMPLE ?= sample_urdfs/arm7.urdf

.PHONY: install demo test test-fast lint format typecheck bench clean

# An editable install leaves jacobcli uncompiled; compileall writes the bytecode once, so that
# start-up stays fast even where PYTHONDONTWRITEBYTECODE keeps Python from caching it.
install:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip
	$(BIN)/python -m pip install -e ".[test]"
	$(BIN)/python -m compileall -q jacobcli

demo:
	$(BIN)/jacob check $(SAMPLE)

test:
	$(BIN)/python -m pytest -q

test-fast:
	$(BIN)/python -m pytest -q -m "not slow"

lint:
	$(BIN)/ruff check jacobcli tests
	$(BIN)/ruff format --check jacobcli tests

format:
	$(BIN)/ruff format jacobcli tests
	$(BIN)/ruff check --fix jacobcli tests

typecheck:
	$(BIN)/mypy jacobcli

# Timings against their anchors, measured side by side (see README, Performance); never fails.
bench:
	$(BIN)/python -m compileall -q jacobcli
	$(BIN)/python bench/run.py

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache .mypy_cache .ruff_cache
