"""``python -m tactile_friction.cli``: the ``tactile`` command line."""

from . import run

if __name__ == "__main__":
    run()
