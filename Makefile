# saacjax: `make train` and `make test` work on a fresh clone (they create .venv first).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

VARIANT ?= saac-msd
TASK    ?= walker_walk
SEEDS   ?= 1
STEPS   ?=
RUN_DIR ?=
ARGS    ?=

EXP    ?= table1

.PHONY: install train test lint bench bench-envs reproduce report clean-cache help

help:
	@echo "make install            create $(VENV) and install saacjax with its pinned dependencies"
	@echo "make train [VARIANT=saac-msd TASK=walker_walk SEEDS=1 STEPS=N RUN_DIR=dir ARGS=...]"
	@echo "make test [TEST_WORKERS=2]  the CPU test suite (2 workers; 0: one process)"
	@echo "make lint               ruff (config in pyproject.toml): pyflakes, pycodestyle, imports"
	@echo "make reproduce EXP=table1|table2|table3|figure5 [SEEDS= STEPS= ARGS=\"--set f=v\"]"
	@echo "make report EXP=table1  tables and figures from results/EXP"
	@echo "make bench              throughput benchmarks on whatever device JAX finds"
	@echo "make bench-envs         env steps/s vs raw mjx.step"

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

train: $(STAMP)
	$(PY) -m saacjax train --variant $(VARIANT) --task $(TASK) --seeds $(SEEDS) \
	  $(if $(STEPS),--steps $(STEPS)) $(if $(RUN_DIR),--run-dir $(RUN_DIR)) $(ARGS)

# 2 workers, a test file per worker at a time (tests/conftest.py orders the files longest
# first); TEST_WORKERS=0 runs the suite in this process.
TEST_WORKERS ?= 2
test: $(STAMP)
	$(PY) -m pytest -q $(if $(filter 0,$(TEST_WORKERS)),,-n $(TEST_WORKERS) --dist loadfile) $(ARGS)

lint: $(STAMP)
	$(PY) -m ruff --version >/dev/null 2>&1 || $(PY) -m pip install -q 'ruff>=0.6'
	$(PY) -m ruff check . $(ARGS)

bench: $(STAMP)
	$(PY) -m saacjax.bench $(ARGS)

bench-envs: $(STAMP)
	$(PY) -m envs.bench $(ARGS)

# SEEDS is passed only when given, so that the protocol's own 9 seeds stay the default.
reproduce: $(STAMP)
	$(PY) -m experiments.run $(EXP) \
	  $(if $(filter command line environment,$(origin SEEDS)),--seeds $(SEEDS)) \
	  $(if $(STEPS),--steps $(STEPS)) $(ARGS)

report: $(STAMP)
	$(PY) -m experiments.report results/$(EXP) $(ARGS)

clean-cache:
	rm -rf .jax_cache
