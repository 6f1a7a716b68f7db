"""Settings of the test session."""

import gc

# The SymPy derivations keep hundreds of thousands of objects alive in their caches, and every
# collection of the oldest generation walks all of them: with the young generation collected
# every 50 000 allocations instead of every 700, a SymPy-heavy test spends about 14 % less time.
gc.set_threshold(50_000, 20, 20)
