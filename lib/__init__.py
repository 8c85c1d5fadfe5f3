"""The book's Python package: every equation the chapters show is computed here.

Modules (import them directly; this file imports nothing heavy so that
``python3 -m lib.tasks`` runs before any dependency is installed):

- :mod:`lib.symbols`  the sympy symbols shared by every chapter, test and check
- :mod:`lib.planar`   planar screw algebra: twists (v, ω), wrenches (f, m), inertia
- :mod:`lib.figures`  the drawings of the two homework systems
- :mod:`lib.tasks`    the set-up, build and test commands of README.md (stdlib only)
"""
