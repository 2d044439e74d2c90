# fdc — make targets. `make demo` installs (into .venv) and runs the demo; `make test` runs the tests.
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin
STAMP   = $(VENV)/.installed

.PHONY: install test fuzz lint bench demo docs clean

# installs (once per change of pyproject.toml), then compiles the simulation kernels of the
# bundled scenarios (`fdc warmup`: a few minutes on first use, seconds once they are cached)
install: $(STAMP)
	$(BIN)/fdc warmup

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test]"
	@touch $(STAMP)

# the checked scenarios of scenarios/ci (JUnit report in results/ci), then the test suite on
# TEST_JOBS processes (pytest-xdist; auto: one per core, 0: all in this one)
TEST_JOBS ?= auto
test: install
	$(BIN)/fdc batch scenarios/ci -o results/ci --junit results/ci/junit.xml --summary results/ci/summary.csv
	$(BIN)/python -m pytest -n $(TEST_JOBS)

# the long fuzz: FUZZ_COUNT mutated input and results files (the test suite runs a short one)
FUZZ_COUNT ?= 2000
FUZZ_SEED  ?= 1
fuzz: install
	$(BIN)/python -m tests.fuzz.fuzz --count $(FUZZ_COUNT) --seed $(FUZZ_SEED)

lint: install
	$(BIN)/ruff check fdc_cli tests bench
	$(BIN)/ruff format --check fdc_cli tests bench

bench: install
	$(BIN)/python -m pip install --quiet -e ".[test,bench]"
	$(BIN)/python bench/bench.py

demo: install
	$(BIN)/fdc trim --speed 45 --altitude 609.6
	@echo
	$(BIN)/fdc sim scenarios/oloop1-elevator-block.yaml -o results/oloop1.h5
	$(BIN)/fdc plot results/oloop1.h5 -o results/oloop1.png
	@echo "demo: results in results/oloop1.h5, figure in results/oloop1.png"

docs: install
	$(BIN)/fdc signals --markdown > docs/signals.md
	$(BIN)/python -m fdc_cli.postprocessing.schema_doc > docs/scenario-file.md
	$(BIN)/python -m fdc_cli.postprocessing.schema_doc control > docs/control-blocks.md
	$(BIN)/python -m fdc_cli.postprocessing.doc_figures docs/figures

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .ruff_cache
