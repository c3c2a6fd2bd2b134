"""Number theory of the root slots: the bound ``MAX_N`` on ``n``, divisors and prime factors.

Examples
--------
>>> divisors(12), prime_factors(12)
((1, 2, 3, 4, 6, 12), (2, 3))
"""

from __future__ import annotations

import math

from ..validation import check_int

__all__ = ["MAX_N", "check_n", "divisors", "is_prime", "prime_factors"]

#: The largest supported number of root slots ``n`` (of groups, designs, and of :func:`divisors` and
#: :func:`prime_factors`): every object of the library stays linear in ``n`` (``Dih_n`` has ``sum_{d | n} (1 + d)``
#: subgroups, at most about ``4.5 n`` here) and each call is answered in well under a second. A larger ``n`` is refused
#: up front with a ``ValueError`` naming ``n`` and this bound.
MAX_N = 2**16


def check_n(n: object, name: str = "n") -> int:
    """``n`` as an int in ``[1, MAX_N]`` (a number of root slots).

    Examples
    --------
    >>> check_n(4)
    4
    >>> check_n(2**61)
    Traceback (most recent call last):
    ...
    ValueError: n must be an int <= 65536 (symdesign.groups.MAX_N), got 2305843009213693952
    """
    n = check_int(n, name, low=1)
    if n > MAX_N:
        raise ValueError(f"{name} must be an int <= {MAX_N} (symdesign.groups.MAX_N), got {n}")
    return n


def divisors(n: int) -> tuple[int, ...]:
    """The positive divisors of ``n`` in increasing order.

    Examples
    --------
    >>> divisors(12)
    (1, 2, 3, 4, 6, 12)
    """
    n = check_n(n)
    small, large = [], []
    for d in range(1, math.isqrt(n) + 1):
        if n % d == 0:
            small.append(d)
            if d != n // d:
                large.append(n // d)
    return tuple(small + large[::-1])


def prime_factors(n: int) -> tuple[int, ...]:
    """The distinct primes dividing ``n``, increasing.

    Examples
    --------
    >>> prime_factors(360)
    (2, 3, 5)
    >>> prime_factors(1)
    ()
    """
    n = check_n(n)
    out, p = [], 2
    while p * p <= n:
        if n % p == 0:
            out.append(p)
            while n % p == 0:
                n //= p
        p += 1
    if n > 1:
        out.append(n)
    return tuple(out)


def is_prime(p: int) -> bool:
    """Whether ``p`` is prime (trial division).

    Examples
    --------
    >>> [p for p in range(10) if is_prime(p)]
    [2, 3, 5, 7]
    """
    return p >= 2 and all(p % q for q in range(2, math.isqrt(p) + 1))
