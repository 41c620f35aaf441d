# make install     create .venv if missing, install the project (pinned deps), compile the commands' hot code once
# make test        make install, then run the fast tests
# make test-slow   every test, the slow ones too
# make bench       simulator (and other) benchmarks, one core
# make bench-ab    this checkout's speed against another commit's, interleaved in one sitting (BASE= ROUNDS=)
# make lint        ruff (pinned in pyproject.toml's dev extra)
# make reproduce-table2   the paper's experiments and Table II (GAMES= SEEDS= WORKERS= OUT= OPPONENT= REPLACE=1)
# make calibration  every scripted player against builtin, a markdown table (GAMES= WORKERS= OUT=)
# make publish    compress the published runs' games, keep seed 0's networks (after a republishing sweep)
# make ablations  one-at-a-time variants of our free choices against builtin (GAMES= SEEDS= WORKERS= OUT= RUNS= VARIANTS=)
# make unit-types  marines learning against builtin armies of other unit types, sized near even (GAMES= SEEDS= WORKERS= OUT=)
# make baselines  PPO from TorchRL (algo=ppo) beside the paper's learners, against builtin and focus_fire (GAMES= SEEDS= WORKERS=)
# Each study target is `scrl <command> key=value ...` (conf/<command>.yaml); run it by hand for other keys.
VENV ?= .venv
PYTHON ?= python3
PY := $(VENV)/bin/python
SCRL := $(VENV)/bin/scrl
STAMP := $(VENV)/.installed
PYTEST_ARGS ?=

.PHONY: install warm test test-slow bench bench-ab lint

install: $(STAMP)

# reinstall when pyproject.toml changes; torch stays pinned there (2.13.0, a CPU build on local disk).
# starcraft_rl.warm compiles every command's hot code once (numba's cache, keyed by the package's
# source), so that the first command plays within seconds and the tests load what it compiled
$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --no-input -e '.[dev]'
	$(PY) -m starcraft_rl.warm
	touch $@

# the same compile again, after an edit of the package (a new source is a new cache folder)
warm: $(STAMP)
	$(PY) -m starcraft_rl.warm

# pytest exits 5 when it collected no tests: say so, and fail
test: $(STAMP)
	@$(PY) -m pytest $(PYTEST_ARGS); rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "error: pytest collected no tests (exit 5)" >&2; fi; exit $$rc

test-slow: $(STAMP)
	$(PY) -m pytest -m "slow or not slow" $(PYTEST_ARGS)

bench: $(STAMP)
	$(PY) -m benchmarks.run $(BENCH)

# without BASE=, the commit before the speed work (benchmarks/ab.py: BEFORE_SPEED_WORK); ROUNDS= default 3
bench-ab: $(STAMP)
	$(PY) -m benchmarks.ab $(if $(BASE),--base $(BASE)) $(if $(ROUNDS),--rounds $(ROUNDS))

lint: $(STAMP)
	$(VENV)/bin/ruff check starcraft_rl tests benchmarks

# make reproduce-table2 [GAMES= SEEDS= WORKERS= OUT= OPPONENT= REPLACE=1]: the paper's six experiments x
# seeds on all cores, then the report (figures and Table II in OUT). Without OUT=, the published settings
# (the files' 50000 games, SEEDS=5) go to results/ (results/builtin with OPPONENT=builtin) and any others
# to a folder of their own under outputs/, so the quick version leaves results/ alone:
#   make reproduce-table2 GAMES=3000 SEEDS=2          (-> outputs/sweep_3000games_2seeds)
# A folder holding runs of another games count or opponent is refused unless REPLACE=1 (those runs are
# deleted and trained again). Rerun after an interruption (Ctrl-C, kill): finished runs are skipped and
# the others resume from their checkpoints.
GAMES ?=
SEEDS ?= 5
WORKERS ?= $(shell nproc 2>/dev/null || echo 2)
OUT ?=
OPPONENT ?=
REPLACE ?=
.PHONY: reproduce-table2
reproduce-table2: $(STAMP)
	$(SCRL) sweep seeds="$(SEEDS)" workers="$(WORKERS)" $(if $(GAMES),games="$(GAMES)") \
	    $(if $(OUT),out="$(OUT)") $(if $(OPPONENT),opponent="$(OPPONENT)") $(if $(REPLACE),replace=true)

# make calibration [GAMES= WORKERS= OUT=]: every scripted player (and the evader) as blue against red=builtin
# at 3v3, 6v6 and 15v16, seed 0, as a markdown table (default 2000 games a row, into results/calibration.md):
#   make calibration GAMES=200 OUT=/tmp/calibration.md          (a quick look)
.PHONY: calibration
calibration: $(STAMP)
	$(SCRL) calibration seed=0 workers="$(WORKERS)" $(if $(GAMES),games="$(GAMES)") $(if $(OUT),out="$(OUT)")

# make ablations [GAMES= SEEDS= WORKERS= OUT= RUNS= VARIANTS=]: the four base experiments (3v3/6v6 x
# sarsa/nfs) against builtin with the defaults and with one free choice changed at a time, and the two
# 6v6 incremental experiments for the defaults and the variants of the carrying-over
# (conf/ablation/<variant>.yaml, the study's list in conf/ablations.yaml), then table.md, table.csv, runs.csv
# and ablations.png. VARIANTS= names some of them, by spaces or commas (the default is always run).
# With the published settings (GAMES=20000 SEEDS=3, every variant) the table and figure go to
# results/ablations and the run folders to outputs/ablations/runs (never under results/: too big);
# other settings go to outputs/ablations_<games>games_<seeds>seeds. A rerun skips finished runs.
ABL_GAMES ?= $(if $(GAMES),$(GAMES),20000)
ABL_SEEDS ?= $(if $(filter file,$(origin SEEDS)),3,$(SEEDS))
RUNS ?=
VARIANTS ?=
comma := ,
space := $(subst ,, )
.PHONY: ablations
ablations: $(STAMP)
	$(SCRL) ablations games="$(ABL_GAMES)" seeds="$(ABL_SEEDS)" workers="$(WORKERS)" \
	    $(if $(OUT),out="$(OUT)") $(if $(RUNS),runs="$(RUNS)") \
	    $(if $(VARIANTS),variants="[$(subst $(space),$(comma),$(strip $(subst $(comma), ,$(VARIANTS))))]") \
	    $(if $(REPLACE),replace=true)

# make unit-types [GAMES= SEEDS= WORKERS= OUT= ENEMIES=]: does the method adapt to other enemies (issue 26)?
# A calibration duel sizes a builtin army of each other unit type against builtin marines near even;
# then the scripts against each army, online Sarsa and NFS from scratch and from the published 6v6
# networks of seed 0 (results/builtin/runs), and those networks played greedily (sweep/unit_types.py).
# With the published settings (GAMES=20000 SEEDS=3, every enemy type) the tables and figure go to
# results/unit-types and the run folders to outputs/unit-types/runs; other settings go to
# outputs/unit-types_<games>games_<seeds>seeds. A rerun skips finished runs.
#   make unit-types GAMES=300 SEEDS=1 ENEMIES=zergling          (a quick look)
UT_SEEDS ?= $(if $(filter file,$(origin SEEDS)),3,$(SEEDS))
ENEMIES ?=
.PHONY: unit-types
unit-types: $(STAMP)
	$(SCRL) unit-types seeds="$(UT_SEEDS)" workers="$(WORKERS)" $(if $(GAMES),games="$(GAMES)") \
	    $(if $(OUT),out="$(OUT)") \
	    $(if $(ENEMIES),enemies="[$(subst $(space),$(comma),$(strip $(subst $(comma), ,$(ENEMIES))))]") \
	    $(if $(REPLACE),replace=true)

# make baselines [GAMES= SEEDS= WORKERS= BASELINE_OPPONENTS=]: the modern baseline, algo=ppo (issue 27: the
# experiments 3v3_ppo, 6v6_ppo, 6v6_incremental_ppo) x seeds against each opponent, one scrl sweep an
# opponent into results/baselines/<opponent> (the published settings: 50000 games, SEEDS=5; any others go to
# outputs/baselines_<games>games_<seeds>seeds_<opponent>), whose report shows the paper's learners' published
# runs beside (results/builtin/runs against builtin, results/runs against focus_fire). A rerun skips
# finished runs.
BASELINE_OPPONENTS ?= builtin focus_fire
.PHONY: baselines
baselines: $(STAMP)
	for opp in $(BASELINE_OPPONENTS); do \
	    beside=results/runs; if [ "$$opp" = builtin ]; then beside=results/builtin/runs; fi; \
	    $(SCRL) sweep experiments="[3v3_ppo,6v6_ppo,6v6_incremental_ppo]" opponent="$$opp" beside="$$beside" \
	        seeds="$(SEEDS)" workers="$(WORKERS)" $(if $(GAMES),games="$(GAMES)") $(if $(REPLACE),replace=true) \
	        || exit $$?; \
	done

# make publish: after a sweep into results/ (make reproduce-table2 [OPPONENT=builtin], make baselines), store
# its runs as published (scrl publish, run/publish.py): games.csv.gz, the networks (weights.npz, a PPO run's
# policy.pt) of seed 0 only. Refused while a run is unfinished; a baselines folder not made yet is skipped.
.PHONY: publish
publish: $(STAMP)
	$(SCRL) publish runs=results/runs weights_seeds=[0]
	$(SCRL) publish runs=results/builtin/runs weights_seeds=[0]
	for opp in $(BASELINE_OPPONENTS); do \
	    if [ -d results/baselines/$$opp/runs ]; then \
	        $(SCRL) publish runs=results/baselines/$$opp/runs weights_seeds=[0] || exit $$?; fi; \
	done
