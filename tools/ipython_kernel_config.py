"""IPython configuration of the kernels the project starts (book build, nbval, papermill tests, make notebooks).

The Makefile copies this file into a fresh IPython directory under .venv (IPYTHONDIR, set for those targets only):

- jupyter-book runs each chapter through myst-nb -> jupyter-cache -> nbclient, which starts its kernel manager with no
  configuration, so jupyter_client's ``KernelManager.transport_encryption`` (CurveZMQ keys for the kernel) cannot be
  switched on from the book's configuration. ipykernel then logged "Kernel is running over TCP without encryption"
  once per chapter. The build's kernels, which listen on loopback only for the length of one chapter, log errors only.
  Errors and everything a cell prints or warns still reach the build log and the pages.
- A fresh profile also keeps a user's own ~/.ipython (startup scripts, magics) out of the book's outputs.
"""

c = get_config()  # noqa: F821 (IPython defines get_config when it loads a configuration file)
c.IPKernelApp.log_level = "ERROR"
c.HistoryManager.enabled = False  # no history database
