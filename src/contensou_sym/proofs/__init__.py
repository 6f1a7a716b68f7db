"""Proofs by ball arithmetic (Arb, through python-flint)."""
