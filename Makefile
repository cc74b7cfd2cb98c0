# Every target creates .venv from scratch when it is missing, so a fresh checkout needs only python3.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install test test-all reproduce check bench bench-ci soak power-matrix lint clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

install: $(STAMP)

lint: $(STAMP)
	$(BIN)/ruff check pfnav tests

# one pytest worker per core (pytest-xdist), each test module on one worker (its fixtures run once)
PARALLEL := -n auto --dist loadfile

test: $(STAMP) lint
	$(BIN)/pytest $(PARALLEL)

test-all: $(STAMP) lint
	$(BIN)/pytest $(PARALLEL) -m 'not power_matrix'

reproduce: $(STAMP)
	$(BIN)/pfnav reproduce all
	$(BIN)/pfnav power all

check: $(STAMP)
	$(BIN)/pfnav check all

bench: $(STAMP)
	$(BIN)/python -m pfnav.bench

bench-ci: $(STAMP)
	$(BIN)/python -m pfnav.bench_ci

# every paper's quick kill matrix (issue 18), one paper per pytest worker; .ci/run runs it after check all
power-matrix: $(STAMP)
	$(BIN)/pytest -n auto --dist load -m power_matrix tests/papers/test_power_matrix.py

soak: $(STAMP)
	$(BIN)/python -m pfnav.bench_soak

clean:
	rm -rf $(VENV) build *.egg-info
