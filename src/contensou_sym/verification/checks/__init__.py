"""Checks run by ``contensou-sym verify``, one module per part of the paper.

Every module here is imported by :func:`contensou_sym.verify.load_checks`; each registers its
checks with :func:`contensou_sym.verify.check`.  Modules run in name order, so they are numbered.
"""
