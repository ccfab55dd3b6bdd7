# The project's two commands: `make demo` and `make test`. All set-up lives here and in
# pyproject.toml; nothing is installed by hand.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp

.PHONY: demo test test-slow lint typecheck schemas clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/ecssgyro check specs/fog-geo-3axis.yaml
	$(BIN)/ecssgyro check specs/mems-leo-smallsat.yaml
	$(BIN)/ecssgyro clauses --summary

lint: $(STAMP)
	$(BIN)/ruff check ecssgyro tests $(wildcard benchmarks)

typecheck: $(STAMP)
	$(BIN)/mypy --strict ecssgyro

test: lint typecheck
	$(BIN)/python -m pytest -q

test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -m slow

schemas: $(STAMP)
	$(BIN)/ecssgyro schema

clean:
	rm -rf $(VENV) build dist .pytest_cache .mypy_cache .ruff_cache
