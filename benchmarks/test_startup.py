"""Start-up benchmark (issue 14): ``tactile predict`` with SI-prefixed units and a texture
preset, and ``tactile --help``, against ``python -c "import numpy"`` timed in the same run.

Target (reported, not asserted): a plain ``tactile predict`` in at most 3x the time of
``python -c "import numpy"``. Each command runs ``ROUNDS`` times, interleaved with the
baseline so that both see the same machine load; the medians and their ratio are printed.
"""

import statistics
import subprocess
import sys
import time

ROUNDS = 9

COMMANDS = {
    "python -c 'import numpy' (baseline)": [sys.executable, "-c", "import numpy"],
    "tactile --help": [sys.executable, "-m", "tactile_friction", "--help"],
    "tactile predict --help": [sys.executable, "-m", "tactile_friction", "predict", "--help"],
    "tactile predict --texture R5-L20 --load 1N": [
        sys.executable, "-m", "tactile_friction", "predict", "--texture", "R5-L20", "--load",
        "1N"],
    "tactile predict --tip-radius 5um --spacing 50um --load 0.2N:5N:6": [
        sys.executable, "-m", "tactile_friction", "predict", "--tip-radius", "5um",
        "--spacing", "50um", "--load", "0.2N:5N:6"],
}


def _time(argv) -> float:
    t0 = time.perf_counter()
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def test_startup_ratio(benchmark, throughput):
    """Median wall time of each command and its ratio to importing numpy, same run."""
    times = {name: [] for name in COMMANDS}
    for argv in COMMANDS.values():              # warm the file cache once
        _time(argv)

    def one_round():
        for name, argv in COMMANDS.items():
            times[name].append(_time(argv))

    benchmark.pedantic(one_round, rounds=ROUNDS, iterations=1)
    base_name = next(iter(COMMANDS))
    base = statistics.median(times[base_name])
    for name in COMMANDS:
        med = statistics.median(times[name])
        info = {"points_per_second": 1.0 / med, "seconds": med}
        if name != base_name:
            info.update(ratio=med / base, baseline=f"'import numpy' ({base * 1e3:.0f} ms)")
            if name.startswith("tactile predict --texture"):
                info["target"] = "<= 3x"
        throughput[f"start-up: {name}"] = info
    assert all(len(v) == ROUNDS for v in times.values())
