"""IPython configuration of every kernel this project's environment starts (book build, nbval, papermill, JupyterLab).

Installed twice (the Makefile does both):

- as ``.venv/etc/ipython/ipython_kernel_config.py``: IPython reads ``sys.prefix/etc/ipython`` for every kernel that
  runs on the environment's Python, whoever starts it: a student's own ``.venv/bin/python -m papermill ...`` or
  ``.venv/bin/jupyter lab`` as much as the Makefile's targets, with no environment variable to remember;
- as the profile of a fresh IPython directory under .venv (``IPYTHONDIR``, set by the Makefile's targets), which also
  keeps a user's own ~/.ipython (startup scripts, magics) out of the book's outputs.

What it sets:

- jupyter-book runs each chapter through myst-nb -> jupyter-cache -> nbclient, which starts its kernel manager with no
  configuration (so do papermill and nbval), so jupyter_client's ``KernelManager.transport_encryption`` (CurveZMQ keys
  for the kernel) cannot be switched on from the book's configuration. ipykernel then logged "Kernel is running over
  TCP without encryption" once per kernel. The kernels, which listen on loopback only for the length of one chapter,
  log errors only. Errors and everything a cell prints or warns still reach the build log, the notebooks and pages.
- no IPython history database.
"""

c = get_config()  # noqa: F821 (IPython defines get_config when it loads a configuration file)
c.IPKernelApp.log_level = "ERROR"
c.HistoryManager.enabled = False  # no history database
