"""tactile serve: a local web explorer on the package's own command line."""

from .app import create_app

__all__ = ["create_app"]
