"""Graded exercise checks: what a student's answer must be, how it is judged, how a class is graded.

Modules:

- :mod:`lib.grading.checks`       ``check(part, answer)`` for the student, ``grade(part, answer)``
  for the grader: judges an answer by what it means, against fingerprints. Student-side, as
  are the modules it dispatches to (below, up to fourbar_models): they import only sympy, numpy,
  :mod:`lib.symbols`, :mod:`lib.homework` and each other (and babel, for the catalog).
- :mod:`lib.grading.answers`      an answer read: its equations as residuals, its symbols
  matched by name to the exercise's placeholders (every spelling the book shows).
- :mod:`lib.grading.evaluation`   the residuals' numbers at the fingerprint points, solved per
  point as a linear system in the unknowns and compared with the reference.
- :mod:`lib.grading.equations`    judges the equations of motion: 1a, 1b, 1c and 2a.
- :mod:`lib.grading.proofs`       judges the proofs 1d and 1e (identities, confirmed symbolically).
- :mod:`lib.grading.forces`       judges 2b: the actuation torque and the pin forces.
- :mod:`lib.grading.feedback`     the verdict (``Result``) and the words of the feedback.
- :mod:`lib.grading.timelimit`    the time limit every sympy call on an answer runs under.
- :mod:`lib.grading.language`     the feedback's language (``set_language``, else
  ``BOOK_LANGUAGE``, else English) and its gettext catalog, ``locale/zh_CN/LC_MESSAGES/
  feedback.po``: every sentence goes through ``_``; ``python -m lib.grading.language [--check]``.
- :mod:`lib.grading.fourbar_models` exercise 2's inertia models and assembly branches: what an
  answer's agreement with each means (student-side, imported by equations and forces).
- :mod:`lib.grading.practice`     the practice problems on the student's side: their symbols
  (``symbols(key)``), statements and checks, from ``book/assignments/practice.json`` alone.
- :mod:`lib.grading.problem_kinds` the practice problems' judges, one per kind (motion,
  quantities, equivalence), on the machinery above.
- :mod:`lib.grading.registry`     every key an answer is checked under — the homework's parts
  and the practice problems — with its points and kind (check, judge, runner, grader).
- :mod:`lib.grading.fingerprints` (instructor) computes the fingerprints from the reference
  modules of :mod:`lib` and writes ``book/assignments/fingerprints.json``:
  ``python -m lib.grading.fingerprints``. Not in the student edition.
- :mod:`lib.grading.wire`         answers to and from text: ``dumps`` (in the student's kernel)
  and ``loads`` (in the grader), which parses with a whitelist and never evaluates text.
- :mod:`lib.grading.sympy_text`   the sympy text (srepr) of an answer rebuilt by whitelisted
  constructors within limits, for ``loads``; the wire's ``LIMITS`` and ``WireError``.
- :mod:`lib.grading.number_sizes` bounds on the bits of the numbers sympy could make as an
  answer is rebuilt (a constructor is called only within them).
- :mod:`lib.grading.runner`       runs one submitted notebook in a fresh, sandboxed kernel with
  time, memory and output limits and takes its answer variables out as text, out of band.
- :mod:`lib.grading.kernel`       the grader's client of one kernel: the zygote that forks it,
  its sandbox, the ZeroMQ requests (connected once, never reconnected).
- :mod:`lib.grading.isolation`    the operating-system sandbox of one kernel: bubblewrap's
  namespaces and mounts, its cgroup and seccomp filter; ``unavailable()`` says how to get them.
- :mod:`lib.grading.cgroups`      the cgroup capping a sandbox's memory, processes and CPU, and
  the sweep that removes a grading run's cgroups.
- :mod:`lib.grading.seccomp`      the sandbox's system-call filter, a hand-assembled BPF program.
- :mod:`lib.grading.zygote`       imports what kernels need once and forks each kernel into its
  sandbox (joins it, drops every right, installs the filter).
- :mod:`lib.grading.judge`        parses and grades each answer's text in a forked child of a
  judge server, with memory and time limits: a blow-up is *undecided*, never a crash.
- :mod:`lib.grading.roster`       the submissions folder: what is graded, under which student
  id, and why the rest is not (links never followed; private copies of the notebooks).
- :mod:`lib.grading.report`       the CSV and the JSON, always whole and valid (odd text escaped,
  spreadsheet formulas neutralised, written atomically).
- :mod:`lib.grade`                the instructor's grader: ``python -m lib.grade SUBMISSIONS...
  --out grades.csv`` (and a JSON of every part's feedback next to it).
- :mod:`lib.grading.edition`      the student edition (assignment notebook, checker,
  fingerprints; no reference solutions): ``python -m lib.grading.edition OUT[.zip]``.
- :mod:`lib.grading.gradescope`   the same grader as a Gradescope autograder:
  ``python -m lib.grading.gradescope autograder.zip`` (setup.sh, run_autograder, the grader,
  the student edition); its run grades the one submitted notebook in the sandbox into
  Gradescope's results.json, one test per part.

The answers (one variable per part, in ``book/assignments/homework.ipynb``)
===========================================================================

Symbols come from :mod:`lib.symbols`: ``ex1`` for exercise 1, ``fourbar`` for exercise 2.
Coordinates are functions of time (``ex1.x1`` is x1(t)); write velocities and accelerations
as ``ex1.x1.diff(t)`` and ``ex1.x1.diff(t, 2)`` (``t`` from :mod:`lib.symbols`). An equation is
a ``sympy.Eq`` or an expression meaning "expression = 0".

========== ==========================================================================
variable   what it holds
========== ==========================================================================
answer_1a  Approach 1's equations of motion in x1, y1, θ: three equations — a list or
           tuple of them, a 3×1 Matrix of expressions, or one Eq between matrices.
answer_1b  Approach 2's equations in x1, y1, x2, y2 and the multiplier λ (``ex1.lam``):
           the four Cartesian equations (optionally with the constraint as a fifth).
           Either sign convention for λ, and any scaling of the constraint function (the
           book's: L̄ = T − V + λc with c = |q1 − q2|² − h²; the feedback names the
           answer's when it is a constant or 2h multiple of that).
answer_1c  The Newton–Euler equations of the rod, in x1, y1, θ (twist v = q̇1, ω = θ̇):
           three equations, in any of the forms of answer_1a. The moment balance may be
           about any point (the origin, particle 1, the centre of mass), and the spatial
           form d/dt(M V) = F with the book's twist V = (q̇1 − θ̇ J q1, θ̇) is fine.
answer_1d  The proof that (a) and (b) are equivalent, as combinations of equations::

               {"a": answer_1a, "b": answer_1b,
                "b_implies_a": T,                 # 3×4 Matrix: T·E_b = E_a
                "a_implies_b": {"lam": λ*, "C": C}}  # 4×3 Matrix: E_b(λ = λ*) = C·E_a

           E_a and E_b are the residuals (left − right) of the student's own answer_1a and
           answer_1b (its four Cartesian equations), with q2 = q1 + h(cos θ, sin θ) put
           into E_b; each identity must hold for every state, acceleration, force and λ.
           When answer_1b has the constraint as a fifth equation, T is 3×5 and C 5×3. A
           direction is credited only if "a" and "b" are themselves right (as 1a, 1b).
answer_1e  The proof that (a) and (c) are equivalent::

               {"a": answer_1a, "c": answer_1c,
                "c_implies_a": M,                 # 3×3 Matrix: M·E_c = E_a
                "a_implies_c": W}                 # 3×3 Matrix: W·E_a = E_c
answer_2a  The four-bar's equation of motion from Euler–Lagrange with θ as the generalized
           coordinate: an Eq or expression that contains τ (``fourbar.tau``) linearly,
           in θ, φ, ψ (``fourbar.theta``, ``.phi``, ``.psi``), their time derivatives and
           the parameters a, h, b, g, m1–m3, I1–I3, G. An answer (2a or 2b) without any
           I_i is judged as point masses (I_i = 0) and as uniform slender rods
           (I_i = m_i L_i²/12, L = a, h, b), which the statement (masses only) allows, and
           accepted if it matches either; with them, as rigid links. With φ, ψ written out as
           functions of θ it must be for the open assembly, sin(ψ − θ − φ) > 0 (see
           "Assembly branches" below).
answer_2b  The actuation torque and the pin forces, either solved::

               {"tau": τ, "F_O": (Fx, Fy), "F_A": ..., "F_B": ..., "F_C": ...}

           (F_O of the ground on link 1, F_A of link 1 on link 2, F_B of link 2 on link 3,
           F_C of the ground on link 3), or as the list of the nine Newton–Euler equations
           of the three links in the unknowns ``fourbar.tau`` and ``fourbar.F_Ox`` ...
           ``fourbar.F_Cy``. Keys are matched by spelling ("F_A", "FA", "τ"), a pin force may
           be two keys ("F_Ox", "F_Oy"), and keys that name no quantity are ignored with a
           note (they cost nothing).
========== ==========================================================================

How an answer is judged
=======================

Equations of motion are equivalent when they determine the same accelerations (and
multiplier, or constraint forces) as functions of state, forces and parameters. The checker
evaluates the answer at the seeded points of the fingerprints (states, forces and parameters;
x(t), ẋ(t), ẍ(t) are independent variables there), solves it for the unknowns (it must be
linear in them) and compares with the fingerprint's values; order, sign, scaling, matrix form,
trigonometric rewriting and substitution of the constraint do not matter. The verdict is one
of ``correct``, ``wrong`` or ``undecided`` (flagged for a human: the evaluation could not
decide, e.g. a time limit). Every sympy call runs under a time limit.

Equations that lose rank at some state are not equivalent to the reference's, which never do
at the points: the points include the special angles θ = 0, ±π/2, π (and, in exercise 2, the
crank angles where the closure's coefficients vanish), and an answer multiplied by cos θ is
wrong there, with the state named; one divided by such a factor is unbounded there, also wrong.

Symbols are matched by name, in every spelling the book shows (a student's own
``Symbol("m1")`` is ex1.m1; ``f_1x``, the sympy name, and ``f1x``, the notation table's "in
code" name, are ex1.f1x; underscores and Greek letters do not matter, case does); λ and τ, which
enter without derivatives, may be plain symbols. Anything the exercise does not have is listed
in the feedback, with the nearest book name ("did you mean f_1x (lib.symbols.ex1.f1x)?").

Assembly branches (exercise 2). The points hold both assemblies of the linkage (open,
sin(ψ − θ − φ) > 0, and crossed). An answer in θ, φ, ψ is right on both. An answer with an
explicit closure φ(θ), ψ(θ) is right on one only; the statement asks for the open one. A
quantity right at every open point gets its full points, the feedback saying it is "right for
the open assembly; the fingerprints test both ..."; one right only at every crossed point gets
none (it answers for the assembly the statement does not ask for), the feedback naming the
branch, with the mistake id ``2a.other_branch`` / ``2b.other_branch``. See
:mod:`lib.grading.fourbar_models`. Common mistakes are recognised by their own
fingerprints — the mistaken formulation's values at the same points — and named with a hint
(``Result.mistakes`` holds their ids, e.g. ``"1b.lambda_sign"``). The points are shared within
an exercise: 1a–1c have the same accelerations, 2a and 2b the same linkages and motions; 1d
and 1e are checked at random points of every variable, drawn with a seed the fingerprints
give.

Points (:mod:`lib.homework`): 1a 10, 1b 10, 1c 10, 1d 15 (7.5 per direction), 1e 15 (7.5 per
direction), 2a 20, 2b 20 (τ 8, each pin force 3).
"""
