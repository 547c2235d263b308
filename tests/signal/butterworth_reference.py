#!/usr/bin/env python3
"""Reference (b, a) of the order-3 Butterworth band-pass 25-55 Hz at fs = 1000 Hz, derived by a
route independent of signal/butterworth.cpp: polynomial substitution instead of poles.

  prototype  H(s) = 1/(s^3 + 2 s^2 + 2 s + 1)            (Butterworth polynomial, n = 3)
  band-pass  s -> (s^2 + W0^2)/(B s), W0^2 = W1 W2, B = W2 - W1, Wi = 2 fs tan(pi fi/fs)
             H(s) = (B s)^3 / [(s^2+W0^2)^3 + 2 (s^2+W0^2)^2 (B s) + 2 (s^2+W0^2) (B s)^2 + (B s)^3]
  bilinear   s = K (z-1)/(z+1), K = 2 fs; numerator and denominator times (z+1)^6,
             a term c s^m becomes c K^m (z-1)^m (z+1)^(6-m).
Plain Python (no scipy on this machine). Run: python3 tests/signal/butterworth_reference.py
"""
import math

def mul(p, q):
    r = [0.0] * (len(p) + len(q) - 1)
    for i, x in enumerate(p):
        for j, y in enumerate(q):
            r[i + j] += x * y
    return r

def add(p, q):
    n = max(len(p), len(q))
    p = [0.0] * (n - len(p)) + p
    q = [0.0] * (n - len(q)) + q
    return [x + y for x, y in zip(p, q)]

def power(p, m):
    r = [1.0]
    for _ in range(m):
        r = mul(r, p)
    return r

fs, f1, f2 = 1000.0, 25.0, 55.0
w1, w2 = (2 * fs * math.tan(math.pi * f / fs) for f in (f1, f2))
B, w0sq = w2 - w1, w1 * w2
# polynomials in s, highest power first
u = [1.0, 0.0, w0sq]            # s^2 + W0^2
bs = [B, 0.0]                   # B s
den = add(add(add(power(u, 3), mul([2.0], mul(power(u, 2), bs))),
              mul([2.0], mul(u, power(bs, 2)))), power(bs, 3))
num = power(bs, 3)
K = 2 * fs

def bilinear(p, degree):
    out = [0.0]
    for i, c in enumerate(p):
        m = len(p) - 1 - i      # power of s
        term = mul([c * K ** m], mul(power([1.0, -1.0], m), power([1.0, 1.0], degree - m)))
        out = add(out, term)
    return out

b = bilinear(num, 6)
a = bilinear(den, 6)
b = [x / a[0] for x in b]
a = [x / a[0] for x in a]
print("b =", ", ".join("%.17g" % x for x in b))
print("a =", ", ".join("%.17g" % x for x in a))
