# Set-up and everyday commands. Only Python 3.11+ and make are assumed on the machine:
# every target bootstraps .venv from pyproject.toml first.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CLUSTER_STAMP := $(VENV)/.cluster-installed
CORES ?= 2

.PHONY: run resume test test-cluster bench lint report clean-venv clean-numba-cache

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

## run: the paper's case on the default config (config/config.yaml): snakemake --cores 2 through wpfts.launch, which
## passes a SIGTERM on to the running jobs (a wear loop then stops at its next step, its checkpoint kept); ARGS passes
## more options, e.g. make run ARGS="--configfile config/robust.yaml" (the operating scenarios)
run: $(STAMP)
	$(BIN)/python -m wpfts.launch --cores $(CORES) $(ARGS)

## resume: continue an interrupted run (README "If a run is interrupted"): unlocks only when no other snakemake
## runs in this directory, removes the temporary files of killed jobs, then re-runs what is incomplete;
## ARGS passes more options, e.g. make resume ARGS="--configfile my.yaml"
resume: $(STAMP)
	$(BIN)/python -m wpfts.resume --cores $(CORES) $(ARGS)

## test: the whole test suite (unit, physics, lint/format, a tiny end-to-end pipeline run), on CORES pytest-xdist
## workers; the tests sharing a fixture run on one worker (tests/conftest.py); TESTCORES=0 runs them in this process
TESTCORES ?= $(CORES)
test: $(STAMP)
	$(BIN)/python -m pytest -q -n $(TESTCORES) --dist loadgroup --no-loadscope-reorder

## test-cluster: a real one-node SLURM cluster (installed and started here, stopped afterwards) runs
## config/test.yaml through the SLURM executor; needs root and apt (Debian's slurm-wlm, munge)
test-cluster: $(CLUSTER_STAMP)
	bash cluster/slurm_local.sh start
	WPFTS_SLURM=1 $(BIN)/python -m pytest -q -s tests/cluster; rc=$$?; bash cluster/slurm_local.sh stop; exit $$rc

# the SLURM executor plugin on top of the test install
$(CLUSTER_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[test,cluster]'
	touch $(CLUSTER_STAMP)

## bench: the benchmarks in bench/ (figures for BENCHMARKS.md)
bench: $(STAMP)
	for b in bench/bench_*.py; do $(BIN)/python $$b || exit 1; done

## lint: Snakemake's linter (all but the per-rule conda lint, see tests/test_pipeline.py), snakefmt, ruff lint and format
lint: $(STAMP)
	$(BIN)/python -m pytest -q tests/test_pipeline.py -k "lint or snakefmt or ruff"

report: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --report results/snakemake-report.zip

clean-venv:
	rm -rf $(VENV)

## clean-numba-cache: remove every cached kernel (they recompile on the next run). The cache lives in a directory named
## by a hash of the package's numba sources (src/wpfts/_numba_cache.py: ~/.cache/wpfts/numba/<version>-<hash>), so an
## edited kernel never meets stale machine code; old directories stay until this target removes them
clean-numba-cache:
	rm -rf "$${WPFTS_NUMBA_CACHE:-$${XDG_CACHE_HOME:-$$HOME/.cache}/wpfts/numba}"
	find src -name '*.nbi' -delete -o -name '*.nbc' -delete
