"""``python -m tactile_friction``: the ``tactile`` command line."""

from .cli import run

if __name__ == "__main__":
    run()
