"""The book's explanatory diagrams: each draws one idea on a configuration computed by lib
(no physics is derived here), with the primitives of :mod:`lib.book.drawing`. Import the
modules directly:

- :mod:`lib.book.diagrams.constraint_force`   exercise 1: the rod's force 2λ(q₁ − q₂) on each
  particle, in tension and in compression
- :mod:`lib.book.diagrams.twist`              the planar twist of a rigid body: the body point at
  the origin, v = q̇ − θ̇ J q, and ω
- :mod:`lib.book.diagrams.free_body`          the four-bar's three links cut free: the pin forces
  F_O … F_C with the book's sign convention, the weights and τ
- :mod:`lib.book.diagrams.special_positions`  the crank–rocker's transmission angle and the
  rocker's limit positions, and a dead point of a linkage that has one
"""
