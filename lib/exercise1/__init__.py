"""Exercise 1: two point masses on a massless rigid rod of length h, in the vertical plane.

One module per chapter of the book's first part (import them directly):

- :mod:`lib.exercise1.system`        the system itself: coordinates, energies, constraint,
  forces, and the substitution of numbers that every formulation uses
- :mod:`lib.exercise1.approach1`     part (a): Euler–Lagrange in generalized coordinates
- :mod:`lib.exercise1.approach2`     part (b): Euler–Lagrange in Cartesian coordinates with a
  Lagrange multiplier
- :mod:`lib.exercise1.newton_euler`  part (c): Newton–Euler with planar twists and wrenches
- :mod:`lib.exercise1.equivalence`   parts (d), (e): the formulations are the same equations
- :mod:`lib.exercise1.simulation`    the three formulations integrated side by side
- :mod:`lib.exercise1.mistakes`      the worked solution's exercise-1 equations, as written
"""
