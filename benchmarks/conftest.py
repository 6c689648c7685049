"""Benchmark summary: throughput and ratios against baselines measured in the same run."""

import pytest

RESULTS: dict[str, dict] = {}


@pytest.fixture(scope="session")
def throughput():
    """Where each benchmark records its points per second (and ratio to a baseline)."""
    return RESULTS


def pytest_terminal_summary(terminalreporter):
    if not RESULTS:
        return
    tr = terminalreporter
    tr.write_sep("=", "tactile-friction throughput (targets are in docs/performance.md)")
    for name, info in RESULTS.items():
        if "seconds" in info:                   # a job timed whole (start-up), not a rate
            line = f"{name}: {info['seconds'] * 1e3:.0f} ms"
        else:
            line = f"{name}: {info['points_per_second']:.3g} points/s"
        if "ratio" in info:
            line += f"; {info['ratio']:.3g}x {info['baseline']}"
        if "target" in info:
            line += f" (target {info['target']})"
        tr.write_line(line)
