"""The book's Python package: every equation the chapters show is computed here.

The packages follow the book's table of contents (import modules directly; this file imports
nothing heavy so that ``python3 -m lib.tasks`` runs before any dependency is installed):

- :mod:`lib.exercise1`  exercise 1, two masses on a rigid rod: the system and its three
  formulations, their equivalence, the simulation, the worked solution's mistakes
- :mod:`lib.fourbar`    exercise 2, the four-bar linkage: kinematics, Euler–Lagrange,
  Newton–Euler, numeric evaluation, the worked solution's mistakes
- :mod:`lib.book`       what draws and shows: figures, plots, animation, widgets, typeset
  output, the Sphinx extension of the HTML book
- :mod:`lib.grading`    the exercise checks, the student edition and the class grader
  (:mod:`lib.grade` is the instructors' command, ``python -m lib.grade``)

and the foundations every package shares:

- :mod:`lib.symbols`   the sympy symbols shared by every chapter, test and check
- :mod:`lib.planar`    planar screw algebra: twists (v, ω), wrenches (f, m), inertia
- :mod:`lib.homework`  the homework's parts, points and answer variables
- :mod:`lib.simulate`  the fixed-step integrator both exercises' simulations use
- :mod:`lib.tasks`     the set-up, build and test commands of README.md (stdlib only)

Physics (:mod:`lib.exercise1`, :mod:`lib.fourbar`, :mod:`lib.planar`, :mod:`lib.symbols`)
imports nothing from :mod:`lib.book` or :mod:`lib.grading` (tests/test_layout.py checks).
"""
