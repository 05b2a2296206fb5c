"""Where the project keeps what it compiles once a machine: ``$AFCS_CACHE``, else ``afcs/`` under
``$XDG_CACHE_HOME`` or ``~/.cache``."""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["cache_root"]


def cache_root():
    """The cache's root folder (not created here)."""
    root = os.environ.get("AFCS_CACHE") or os.path.join(os.environ.get("XDG_CACHE_HOME") or
                                                        os.path.expanduser("~/.cache"), "afcs")
    return Path(root)
