# railride: every task sets up its own pinned environment in .venv first.
#   make book   build the HTML book into _build/html (open _build/html/index.html)
#   make test   lint, library tests, notebook checks (nbval), the strict book build and its check in a browser
#   make lab    open the chapters (book/) in JupyterLab, from the pinned environment
#   make notebooks   re-execute the notebooks in place after changing the library
#   make bench  speed benchmarks: the comfort-index sweep and the EN 12299 time-domain method

PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin
STAMP   = $(VENV)/.installed

.PHONY: book test lint unit nbval bookcheck browser chromium lab notebooks bench clean

# Every kernel a target starts (the book build, nbval, papermill, make notebooks) uses a fresh IPython profile of the
# project's own (tools/ipython_kernel_config.py): no user startup files, and no kernel warning a reader must ignore.
PROFILE = $(VENV)/ipython/profile_default/ipython_kernel_config.py
KERNELS = IPYTHONDIR=$(CURDIR)/$(VENV)/ipython
JUPYTER_BOOK = $(KERNELS) $(BIN)/jupyter-book build --all . -W -n --keep-going

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $(STAMP)

$(PROFILE): tools/ipython_kernel_config.py $(STAMP)
	mkdir -p $(dir $(PROFILE))
	cp tools/ipython_kernel_config.py $(PROFILE)

book: $(STAMP) $(PROFILE)
	$(JUPYTER_BOOK)
	@echo "The book is at _build/html/index.html"

test: lint unit nbval bookcheck browser

lint: $(STAMP)
	$(BIN)/ruff check railride tests benchmarks tools book
	$(BIN)/ruff format --check railride tests benchmarks tools

unit: $(STAMP) $(PROFILE)
	$(KERNELS) $(BIN)/python -m pytest tests --ignore=tests/test_browser.py

nbval: $(STAMP) $(PROFILE)
	$(KERNELS) $(BIN)/python -m pytest --nbval book --nbval-sanitize-with book/sanitize.cfg -p no:cacheprovider

bookcheck: $(STAMP) $(PROFILE)
	rm -rf _build
	$(JUPYTER_BOOK)

# Opens every page of the built book in headless Chromium (tests/test_browser.py); screenshots in _build/screenshots.
browser: $(STAMP) $(PROFILE) chromium
	$(BIN)/python -m pytest tests/test_browser.py -p no:cacheprovider

# Debian's Chromium for the browser test, where it can be installed (root and apt-get); elsewhere the test skips.
chromium:
	@command -v chromium >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 && \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; } || \
	  echo "Chromium is not installed and could not be (that needs root and apt-get): the browser test will skip"

# JupyterLab on the chapters; jupytext (pinned) opens book/CHAPTER.md as a notebook and keeps the .ipynb in step.
lab: $(STAMP) $(PROFILE)
	$(KERNELS) $(BIN)/jupyter lab book $$([ "$$(id -u)" = 0 ] && echo --allow-root)

notebooks: $(STAMP) $(PROFILE)
	$(KERNELS) $(BIN)/python tools/run_notebooks.py

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_sweep.py
	$(BIN)/python benchmarks/bench_standard.py

clean:
	rm -rf _build $(VENV) *.egg-info
