"""The claims of section 3 (the comfort chapter): the EN 12299 weighting and the Gaussian comfort index."""

from __future__ import annotations

__all__: list[str] = []
