"""Bounds on the sizes of the numbers in sympy objects, for :func:`lib.grading.wire.loads`.

sympy evaluates as it builds: ``Pow(Mul(Integer(2**300), x), Integer(1000))`` *is* a 300 000-bit
number times ``x**1000``, and one more power a 10**8-bit one. So the builder of
:mod:`lib.grading.sympy_text` gives every object it builds a :class:`Size`, a bound in bits on
the numbers it holds and on those sympy's evaluation could make from them, computed from the
bounds of its arguments before the constructor is called, and refuses a call whose bound is
too large. The rules: sums add the numerators' bits to the sum of the denominators'
(:func:`sum_size`), products add bits (:func:`product_size`), a power p/q multiplies them by
about |p|/q + min(q, |p|) (:func:`power_size`), elementary functions of inverse functions
square (:func:`function_size`), ``exp(c*log(b))`` is a power (:func:`exp_size`), and what
``re`` and ``im`` multiply out is bounded by :func:`expanded_size`. A bound may be far above
the numbers sympy makes; it must never be below them. What to refuse, and the limits, are
:mod:`lib.grading.sympy_text`'s; nothing here refuses anything.

>>> import sympy as sp
>>> size_of_rational(sp.Rational(-5, 3))         # -5 has 3 bits; a denominator 3, 2
Size(num=3, den=2)
>>> power_size(Size(11, 0), sp.Integer(3), size_of_rational(sp.Integer(3)))  # (2**10 x)**3
Size(num=35, den=0)
>>> (sp.Integer(2)**10)**3 < 2**35
True
"""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

__all__ = ["NO_NUMBERS", "Size", "exp_size", "expanded_size", "function_size", "is_radical",
           "is_sum", "power_size", "product_size", "radical_numerator", "same",
           "size_of_number", "size_of_rational", "sum_size"]


class Size(NamedTuple):
    """A bound, in bits, on the numbers of a built object *and on every number sympy's
    automatic evaluation could make from them* when the object is put into a whitelisted
    constructor: ``num`` bounds any numerator and log2 of the sum of the magnitudes of the
    object's coefficients when multiplied out (a power or a product multiplies that sum, and
    ``re`` expands powers); ``den`` bounds any denominator and a common denominator of all of
    them (sums multiply denominators)."""

    num: int = 0
    den: int = 0

    @property
    def most(self) -> int:
        return max(self.num, self.den)


NO_NUMBERS = Size()


def same(bits: int) -> Size:
    return Size(bits, bits)


def size_of_rational(number: sp.Rational) -> Size:
    return Size(abs(int(number.p)).bit_length(), (int(number.q) - 1).bit_length())


def size_of_number(value) -> Size:
    if isinstance(value, sp.Rational):
        return size_of_rational(value)
    # pi, E, EulerGamma: cos(pi) = -1, exp(I*pi/3) = 1/2 + sqrt(3)*I/2
    return Size(2, 2) if isinstance(value, sp.NumberSymbol) else NO_NUMBERS


def sum_size(sizes) -> Size:
    """p1/q1 + ... + pn/qn = (p1 q2...qn + ...)/(q1...qn): like terms' coefficients add."""
    sizes = list(sizes)
    den = sum(s.den for s in sizes)
    return Size(max((s.num for s in sizes), default=0) + den + len(sizes).bit_length(), den)


def _power_factor(exponent: sp.Rational) -> int:
    """How many times the bits of a base's numbers an exponent p/q can multiply: the integer
    part b**ceil(|p|/q), and the radical Integer**Rational leaves, whose radicand can be
    b**min(q-1, |p|) (sympy collects the prime factors' leftover powers: 45**(999/1000) is
    3*(3**998*5**999)**(1/1000))."""
    p, q = abs(int(exponent.p)), int(exponent.q)
    return -(-p // q) + min(q - 1, p) + 1


def power_size(base: Size, exponent: sp.Rational, exponent_size: Size,
                radical_numerator: int = 0, summand: bool = True) -> Size:
    """A power's numbers: the base's raised (a number distributes over a product, and
    exponents of a power of a power multiply); a numeric radical r**(a/b) inside the base is
    raised to (a/b)(p/q), whose radicand can be r**(|a p|)."""
    factor = _power_factor(exponent)
    if radical_numerator:
        factor += radical_numerator * (abs(int(exponent.p)) + 1)
    p = abs(int(exponent.p))
    if exponent.q == 1 and not radical_numerator:
        if exponent.p > 0:  # (P/Q)**p = P**p/Q**p
            return Size(p * base.num + exponent_size.num, p * base.den)
        if not summand:  # (P/Q)**-p = Q**p/P**p, and the numbers inside stay
            return Size(max(base.num, p * base.den) + exponent_size.num,
                         max(base.den, p * base.num))
    # a root, or the reciprocal of a sum (1/(a + b*I) = (a - b*I)/(a**2 + b**2)), mixes them
    return same(factor * base.most + exponent_size.num + exponent_size.den)


_INVERSES = (sp.asin, sp.acos, sp.atan, sp.acot, sp.asec, sp.acsc, sp.asinh, sp.acosh,
             sp.atanh)


def _of_an_inverse(argument) -> bool:
    """sin(acos(r)), cos(pi - atan(r)): a function sympy evaluates on an inverse function
    (a multiple of pi is split off first; sums and multiple angles are not expanded)."""
    terms = [t for t in sp.Add.make_args(argument) if not t.as_coeff_Mul()[1] == sp.pi]
    return len(terms) == 1 and isinstance(terms[0].as_coeff_Mul()[1], _INVERSES)


def function_size(name: str, arguments, sizes) -> Size:
    """An elementary function's numbers. Abs, sign and atan2, and a function of an inverse
    function, can square the arguments': Abs(a + b*I) = sqrt(a**2 + b**2), sin(acos(r)) =
    sqrt(1 - r**2), atan2(I, r) = -I*log(sqrt(r**2 - 1)/...); otherwise they are the
    argument's, or a value of sympy's tables (cos(pi/12) = sqrt(2)/4 + sqrt(6)/4): 2 bits
    more at most. Even without numbers it can make small ones: sin(atan(y)) = y/sqrt(y**2 + 1).
    """
    if name in ("Abs", "sign", "atan2") or any(_of_an_inverse(a) for a in arguments):
        total = sum(s.num + s.den for s in sizes)
        return Size(2 * total + 2, 2 * total + 1)
    return Size(max(s.num for s in sizes) + 2, max(s.den for s in sizes) + 1)


def exp_size(argument, size: Size) -> Size:
    """exp(c*log(b) + ...) is b**c * ...: a power per term of the argument."""
    if not argument.has(sp.log):
        return function_size("exp", [argument], [size])
    factor = max((_power_factor(r) for r in argument.atoms(sp.Rational)), default=1)
    terms = len(sp.Add.make_args(argument))
    return same(terms * factor * size.most + size.most + terms.bit_length())


def is_radical(factor) -> bool:
    return isinstance(factor, sp.Pow) and isinstance(factor.base, sp.Rational) \
        and isinstance(factor.exp, sp.Rational) and factor.exp.q != 1


def radical_numerator(value) -> int:
    """The largest |a| of the numeric radicals r**(a/b) among a product's factors (0: none)."""
    return max((abs(int(f.exp.p)) for f in sp.Mul.make_args(value) if is_radical(f)),
               default=0)



def is_sum(factor) -> bool:
    """A sum or a power of one: a factor whose numbers a product leaves alone."""
    return isinstance(factor.as_base_exp()[0], sp.Add)


def product_size(factors, sizes) -> Size:
    """A product's numbers: the factors' coefficients multiply (and a number distributes over a
    sum: 2*(x + 3) is 2*x + 6); the numbers inside the factors that are sums stay as they are
    (a product of sums, or of their powers, is not multiplied out as it is built)."""
    sums = [s for f, s in zip(factors, sizes, strict=True) if is_sum(f)]
    others = [s for f, s in zip(factors, sizes, strict=True) if not is_sum(f)]
    return Size(sum(s.num for s in others) + max((s.num for s in sums), default=0)
                 + len(sizes).bit_length(),
                 sum(s.den for s in others) + max((s.den for s in sums), default=0))


def expanded_size(value, seen: dict) -> Size:
    """The numbers of ``value`` multiplied out — what re() and im() make of it: a product's
    coefficients all multiply, a power of a sum is expanded (multinomial coefficients)."""
    key = id(value)
    if key not in seen:
        if isinstance(value, sp.Rational):
            size = size_of_rational(value)
        elif not value.args:
            size = NO_NUMBERS
        else:
            inner = [expanded_size(a, seen) for a in value.args]
            if isinstance(value, sp.Add):
                size = sum_size(inner)
            elif isinstance(value, sp.Mul):
                size = Size(sum(s.num for s in inner) + len(inner).bit_length(),
                             sum(s.den for s in inner))
            elif isinstance(value, sp.Pow) and isinstance(value.exp, sp.Rational):
                size = power_size(inner[0], value.exp, inner[1])
            else:
                size = same(2 * sum(s.num + s.den for s in inner) + 2)
        seen[key] = (value, size)  # the object is kept, so that its id is not reused
    return seen[key][1]

