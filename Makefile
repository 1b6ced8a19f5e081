# heliflight: every target sets up its own virtual environment on a fresh machine.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
GEN := $(PY) -m derivation.generate
LATEX_DIR := build/latex

.PHONY: all demo test test-quick generate check-generated latex lint bench clean

all: test

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

demo: $(STAMP)
	$(PY) -m heliflight demo --out out

# The suite regenerates generated/ once and compares it with the committed files (the check of
# check-generated, not run twice). Three jobs share the two cores: the regeneration (from an
# empty cache; its tests wait for it), the nojit tests with numba's JIT off so that coverage also
# sees the generated code, and the whole suite over two pytest-xdist workers (which share the
# numba cache); the coverage of the last two is combined into one report. The regeneration also
# pickles each module's derivation, which the sympy checks of both passes read instead of deriving
# again (HELIFLIGHT_REGENERATION names its folder; tests/generate_saving.py). TESTS narrows the main
# suite (default: all; the regeneration then runs in the suite, only if a test needs it).
COV := --cov=heliflight --cov=generated --cov-report=
TESTS ?=
WORKERS ?= 2
REGENERATION := $(CURDIR)/build/regeneration

test: $(STAMP)
	mkdir -p build && rm -rf build/.coverage.jit build/.coverage.nojit $(REGENERATION)
	if [ -z "$(TESTS)" ]; then $(PY) -m tests.regenerate $(REGENERATION) >/dev/null 2>&1 & fi; \
	if [ -z "$(TESTS)" ]; then export HELIFLIGHT_REGENERATION=$(REGENERATION); fi; \
	NUMBA_DISABLE_JIT=1 COVERAGE_FILE=build/.coverage.nojit $(PY) -m pytest -m nojit -q \
		-p no:cacheprovider $(COV) > build/nojit.log 2>&1 & nojit=$$!; \
	COVERAGE_FILE=build/.coverage.jit $(PY) -m pytest -n $(WORKERS) --dist loadgroup \
		--durations=12 $(COV) \
		$(TESTS); main=$$?; \
	wait $$nojit; other=$$?; \
	echo "--- NUMBA_DISABLE_JIT=1 pass (build/nojit.log):"; \
	if [ $$other -eq 0 ]; then tail -n 1 build/nojit.log; else cat build/nojit.log; fi; \
	$(PY) -m coverage combine --keep build/.coverage.jit build/.coverage.nojit >/dev/null \
		&& $(PY) -m coverage report; \
	test $$main -eq 0 && test $$other -eq 0

# The quick loop while editing: everything but the regeneration and the subprocess tests.
test-quick: $(STAMP)
	$(PY) -m pytest -n $(WORKERS) --dist loadgroup -m "not slow" -q

generate: $(STAMP)
	$(GEN)

check-generated: $(STAMP)
	$(GEN) --check

latex: $(STAMP)
	@command -v pdflatex >/dev/null || { \
		echo "pdflatex missing: installing Debian's texlive packages"; \
		apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
			texlive-latex-base texlive-latex-recommended texlive-fonts-recommended lmodern; }
	mkdir -p $(LATEX_DIR)
	$(PY) -m derivation.latex --out $(LATEX_DIR)/heliflight_equations.tex
	cd $(LATEX_DIR) && pdflatex -interaction=nonstopmode -halt-on-error heliflight_equations.tex >/dev/null \
		&& pdflatex -interaction=nonstopmode -halt-on-error heliflight_equations.tex >/dev/null
	@echo "wrote $(LATEX_DIR)/heliflight_equations.pdf"

lint: $(STAMP)
	$(PY) -m ruff check derivation heliflight tests
	$(PY) -m ruff format --check derivation heliflight tests

bench: $(STAMP)
	$(PY) -m pip install --quiet -e '.[bench]'
	$(PY) -m heliflight.benchmarks --out bench.json

clean:
	rm -rf $(VENV) build out bench.json .pytest_cache .ruff_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
