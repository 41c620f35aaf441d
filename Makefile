# make test        create .venv if missing, install the project (pinned deps), run the fast tests
# make test-slow   every test, the slow ones too
# make bench       simulator (and other) benchmarks, one core
# make lint        ruff
# make reproduce-table2   the paper's experiments and Table II (GAMES= SEEDS= WORKERS= OUT= OPPONENT=)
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

# make reproduce-table2 [GAMES= SEEDS= WORKERS= OUT= OPPONENT=]: the paper's six experiments x seeds on all
# cores, then the report (figures and Table II in OUT). Rerun after an interruption: finished runs are
# skipped and partial runs resume from their checkpoints. Quick version: make reproduce-table2 GAMES=3000 SEEDS=2
GAMES ?= 50000
SEEDS ?= 5
WORKERS ?= $(shell nproc 2>/dev/null || echo 2)
OUT ?= results
OPPONENT ?=
.PHONY: reproduce-table2
reproduce-table2: $(STAMP)
	$(PY) -m starcraft_rl.sweep --games $(GAMES) --seeds $(SEEDS) --workers $(WORKERS) --out $(OUT) $(if $(OPPONENT),--opponent $(OPPONENT))
