"""Exercise 2: the four-bar linkage — kinematics, Euler–Lagrange and Newton–Euler.

The conventions (geometry, branches, pin-force signs) are stated once, in
:mod:`lib.fourbar.linkage`. The package hands on the public names of its modules, so that
``from lib import fourbar`` is all a chapter needs:

>>> from lib import fourbar
>>> lb = fourbar.FourBar(a=1.0, h=3.0, b=2.5, g=3.0, m1=1.0, m2=2.0, m3=1.5)
>>> fourbar.grashof(lb).label
'crank-rocker'
>>> round(float(fourbar.inverse_dynamics(lb, theta=0.5, theta_dot=2.0, theta_ddot=0.0)["tau"]), 6)
11.788048

Modules:

- :mod:`lib.fourbar.linkage`       the linkage (:class:`FourBar`), its conventions
- :mod:`lib.fourbar.rotatability`  Grashof's classification, the crank's assembly range, its
  dead points and the rocker's limit positions, as sympy formulas (one source for lib and the
  browser)
- :mod:`lib.fourbar.kinematics`    loop closure and its solution, velocity and acceleration
  ratios, the transmission angle, centres of mass (symbolic)
- :mod:`lib.fourbar.lagrange`      energies, generalized inertia, Euler–Lagrange torque,
  constrained Lagrange equations (symbolic)
- :mod:`lib.fourbar.newton_euler`  Newton–Euler per link in screw form, the 9×9 system
  (symbolic)
- :mod:`lib.fourbar.numeric`       closure, inverse dynamics and the one-coordinate model,
  lambdified once from the symbolic results
- :mod:`lib.fourbar.mistakes`      the worked solution's four-bar equations, as written
"""

from lib.fourbar.kinematics import (
    DDPHI,
    DDPSI,
    DPHI,
    DPSI,
    acceleration_ratios,
    centres_of_mass,
    closure_solution,
    loop_closure,
    transmission_angle,
    velocity_ratios,
)
from lib.fourbar.lagrange import (
    LAMBDA,
    constrained_lagrange_equations,
    euler_lagrange_torque,
    generalized_inertia,
    kinetic_energy,
    potential_energy,
)
from lib.fourbar.linkage import (
    ASSEMBLY_TOLERANCE,
    BRANCHES,
    DEAD_POINT_TOLERANCE,
    PARAMETERS,
    FourBar,
)
from lib.fourbar.newton_euler import newton_euler_equations
from lib.fourbar.numeric import (
    METHODS,
    closure,
    generalized_dynamics,
    inverse_dynamics,
    transmission_angle_at,
)
from lib.fourbar.rotatability import (
    GRASHOF_LABELS,
    GrashofResult,
    LimitPosition,
    dead_points,
    grashof,
    limit_positions,
)

__all__ = [
    "ASSEMBLY_TOLERANCE",
    "BRANCHES",
    "DDPHI",
    "DDPSI",
    "DEAD_POINT_TOLERANCE",
    "DPHI",
    "DPSI",
    "GRASHOF_LABELS",
    "LAMBDA",
    "METHODS",
    "PARAMETERS",
    "FourBar",
    "GrashofResult",
    "LimitPosition",
    "acceleration_ratios",
    "centres_of_mass",
    "closure",
    "closure_solution",
    "constrained_lagrange_equations",
    "dead_points",
    "euler_lagrange_torque",
    "generalized_dynamics",
    "generalized_inertia",
    "grashof",
    "inverse_dynamics",
    "kinetic_energy",
    "limit_positions",
    "loop_closure",
    "newton_euler_equations",
    "potential_energy",
    "transmission_angle",
    "transmission_angle_at",
    "velocity_ratios",
]
