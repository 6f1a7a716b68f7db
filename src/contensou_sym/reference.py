"""First-principles reference values in mpmath, at any precision (placeholder; issue 2 item 5)."""

# =================================================================== friction law (issue 2) =====

# =================================================================== rolling sphere (issue 5) =====
