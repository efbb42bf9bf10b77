# CI: the README's test command (`make test`: ruff, pytest, nbval under a second OpenBLAS kernel, strict book build,
# browser checks) on every push and pull request. The built book and the browser screenshots are kept as artifacts,
# also when a check fails.
name: CI

on:
  push:
  pull_request:

permissions:
  contents: read  # check out the repository; nothing else

concurrency:
  # A newer push to the same branch or pull request supersedes the run in progress.
  group: ci-${{ github.ref }}
  cancel-in-progress: true

jobs:
  test:
    name: make test
    # Any x86-64 runner gives the same verdict: the runners are a mix of CPU models (Intel, AMD; with and without
    # AVX-512), and what the notebooks and doctests print does not depend on the CPU. `make test` re-runs nbval and the
    # doctests under a second OpenBLAS kernel (Prescott, and numpy without AVX2/AVX-512) to keep it so.
    # arm64 was considered and is not run: the Makefile would use OpenBLAS's generic ARMV8 kernel as the second one,
    # but nobody has run `make test` on an arm64 machine yet. To try it, add a job with `runs-on: ubuntu-24.04-arm`
    # (debian:trixie and setup-python both have arm64 builds).
    runs-on: ubuntu-24.04
    # Chromium from a distribution's packages: on Ubuntu, `chromium` and `chromium-browser` are only transitional
    # debs that install the snap, and the runner's preinstalled Chrome is not a distribution package. Debian still
    # ships Chromium as an ordinary .deb, so the job runs in a Debian 13 (trixie) container on the Ubuntu runner.
    # actions/setup-python then takes Python 3.11 from the runner's tool cache, which GitHub mounts into the
    # container; those builds are made for Ubuntu 24.04 (glibc 2.39) and run on trixie (glibc 2.41) once the shared
    # libraries installed below are present. (Debian 12's glibc 2.36 is too old for them.)
    container:
      image: debian:trixie
    timeout-minutes: 60
    env:
      CI: "true"
    steps:
      - name: Install make, git and Chromium from Debian's packages
        run: |
          apt-get update
          apt-get install --yes --no-install-recommends \
            ca-certificates git make chromium fonts-dejavu-core fonts-liberation \
            libbz2-1.0 libffi8 libgdbm6t64 liblzma5 libncursesw6 libreadline8t64 libsqlite3-0 libssl3t64 zlib1g
          chromium --version

      - name: Check out
        uses: actions/checkout@3d3c42e5aac5ba805825da76410c181273ba90b1 # v7.0.1
        with:
          persist-credentials: false

      - name: Set up Python 3.11
        uses: actions/setup-python@5fda3b95a4ea91299a34e894583c3862153e4b97 # v7.0.0
        with:
          python-version: "3.11"
          cache: pip
          cache-dependency-path: requirements.txt

      - name: make test
        run: make test

      - name: Keep the built book and the screenshots
        if: always()
        uses: actions/upload-artifact@043fb46d1a93c77aae656e7c1c64a875d1fc6a0a # v7.0.1
        with:
          name: book-html-and-screenshots
          path: |
            _build/html
            _build/screenshots
          if-no-files-found: warn
          retention-days: 14
