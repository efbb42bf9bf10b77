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

# The repository's home: set `url` here and the same value in pyproject.toml's [project.urls] (a test checks that
# they agree). While it is the placeholder, tools/repository_buttons.py keeps the repository and issue buttons off.
repository:
  url: https://github.com/OWNER/railride  # PLACEHOLDER: replace OWNER with the account or organisation
  path_to_book: .
  branch: main

html:
  use_repository_button: true
  use_issues_button: true
  use_download_button: true
  home_page_in_navbar: true
  # The code is MIT-licensed (LICENSE); the book's text and figures are CC BY 4.0.
  extra_footer: |
    <p>Code: MIT licence. Text and figures: <a href="https://creativecommons.org/licenses/by/4.0/">CC BY 4.0</a>.</p>

latex:
  latex_documents:
    targetname: railride.tex

sphinx:
  local_extensions:
    repository_buttons: tools
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    numfig: false
    html_show_copyright: false
