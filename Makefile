# railride: every task sets up its own pinned environment in .venv first.
#   make book   build the HTML book into _build/html (open _build/html/index.html)
#   make test   lint, library tests, notebook checks (nbval) and the strict book build
#   make notebooks   re-execute the notebooks in place after changing the library
#   make bench  speed benchmark of the comfort-index sweep

PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin
STAMP   = $(VENV)/.installed

.PHONY: book test lint unit nbval bookcheck notebooks bench clean

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $(STAMP)

book: $(STAMP)
	$(BIN)/jupyter-book build --all . -W -n --keep-going
	@echo "The book is at _build/html/index.html"

test: lint unit nbval bookcheck

lint: $(STAMP)
	$(BIN)/ruff check railride tests benchmarks tools book

unit: $(STAMP)
	$(BIN)/python -m pytest tests

nbval: $(STAMP)
	$(BIN)/python -m pytest --nbval book --nbval-sanitize-with book/sanitize.cfg -p no:cacheprovider

bookcheck: $(STAMP)
	rm -rf _build
	$(BIN)/jupyter-book build --all . -W -n --keep-going

notebooks: $(STAMP)
	$(BIN)/python tools/run_notebooks.py

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_sweep.py

clean:
	rm -rf _build $(VENV) *.egg-info
