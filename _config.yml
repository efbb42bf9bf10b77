# Jupyter Book 1.x configuration (jupyter-book>=1.0.4.post1,<2: see requirements.txt)
title: "railride: geometric filtering and ride comfort, reproduced"
author: railride developers
copyright: "2026"
only_build_toc_files: true
# The chapters' sources are the MyST notebooks book/*.md; the executed book/*.ipynb beside them are derived
# (tools/run_notebooks.py) for nbval, papermill and students, and are not built a second time.
exclude_patterns: [_build, .venv, ".*", "**/.*", "**.ipynb_checkpoints", README.md, tests, benchmarks, tools, railride, "book/*.ipynb"]

execute:
  # Every build re-runs every notebook (and `make book` passes --all, so Sphinx re-reads every page):
  # the HTML always shows the current library.
  execute_notebooks: force
  timeout: 300
  allow_errors: false

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist]

bibtex_bibfiles:
  - book/references.bib

html:
  use_issues_button: false
  use_repository_button: false
  home_page_in_navbar: true

latex:
  latex_documents:
    targetname: railride.tex

sphinx:
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    numfig: false
    html_show_copyright: false
