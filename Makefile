# make test        create .venv if missing, install the project (pinned deps), run the fast tests
# make test-slow   every test, the slow ones too
# make bench       simulator (and other) benchmarks, one core
# make lint        ruff
VENV ?= .venv
PYTHON ?= python3
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
PYTEST_ARGS ?=

.PHONY: install test test-slow bench lint

install: $(STAMP)

# reinstall when pyproject.toml changes; torch stays pinned there (2.13.0, a CPU build on local disk)
$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --no-input -e '.[dev]'
	touch $@

# pytest exits 5 when it collected no tests: say so, and fail
test: $(STAMP)
	@$(PY) -m pytest $(PYTEST_ARGS); rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "error: pytest collected no tests (exit 5)" >&2; fi; exit $$rc

test-slow: $(STAMP)
	$(PY) -m pytest -m "slow or not slow" $(PYTEST_ARGS)

bench: $(STAMP)
	$(PY) -m benchmarks.run $(BENCH)

lint: $(STAMP)
	$(VENV)/bin/ruff check starcraft_rl tests benchmarks

# reproduce-table2: the paper's Table II (written by the developer of the experiments; not here yet)
