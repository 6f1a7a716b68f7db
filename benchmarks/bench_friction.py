"""Speed and accuracy of every method for the friction law.

    python benchmarks/bench_friction.py            # full: 1e5 accuracy points, 1e6 speed, 15 rounds
    python benchmarks/bench_friction.py --quick    # ~1-2 minutes
    python benchmarks/bench_friction.py --speed-only [--rounds N]   # speed ratios on 1e6 k only
    CONTENSOU_SYM_NO_NUMBA=1 python benchmarks/bench_friction.py --speed-only   # the NumPy path

Writes benchmarks/out/bench.md (table, ulps per decade, speed ratios to np.arcsin, import and
first-call times) and the charts cost_vs_error.png, error_vs_k_<quantity>.png.
"""

import argparse
import sys

from contensou_sym.bench import main

if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--out", default="benchmarks/out")
    p.add_argument("--speed-only", action="store_true", help="only the speed ratios to np.arcsin")
    p.add_argument("--rounds", type=int, default=None, help="interleaved rounds (--speed-only)")
    sys.exit(main(p.parse_args()))
