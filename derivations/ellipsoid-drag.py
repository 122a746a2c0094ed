#!/usr/bin/env python3
"""Drag matrices of solid ellipsoids in Stokes flow, for the ellipsoid
swimmers in swimmers/ (provenance of their numbers; run: python3 ellipsoid-drag.py).

Closed forms (viscosity mu = 1), semi-axes a1, a2, a3 along the body axes,
reference point the centre (the 6x6 drag is diagonal in the principal frame):
  translation (Oberbeck 1876):  F_i = 16 pi / (chi + a_i^2 alpha_i) U_i
  rotation (Edwardes 1892, Jeffery 1922):
                                T_i = (16 pi / 3) (a_j^2 + a_k^2) / (a_j^2 alpha_j + a_k^2 alpha_k) w_i
  with alpha_i = int_0^inf dl / ((a_i^2 + l) Delta(l)),  chi = int_0^inf dl / Delta(l),
  Delta(l) = sqrt((a1^2 + l)(a2^2 + l)(a3^2 + l)),
as in Kim & Karrila, Microhydrodynamics (1991), section 3.3. In Carlson's
symmetric integrals: alpha_i = (2/3) R_D(a_j^2, a_k^2, a_i^2), chi = 2 R_F(a1^2, a2^2, a3^2).
Checks: a sphere gives 6 pi a and 8 pi a^3; a slender prolate spheroid gives
16 pi a b^2 / 3 about its axis and 8 pi a^3 / (3 (ln(2a/b) - 1/2)) about a
short axis (slender-body theory).
The semi-axes are scaled so that the radius of gyration of the uniform solid,
sqrt((a1^2 + a2^2 + a3^2)/5), is 1, the paper's unit of length.
"""
import mpmath as mp

mp.mp.dps = 40


def drag(ratios):
    s = mp.sqrt(mp.mpf(5) / sum(mp.mpf(x) ** 2 for x in ratios))
    ax = [mp.mpf(x) * s for x in ratios]
    sq = [a * a for a in ax]
    chi = 2 * mp.elliprf(*sq)
    alpha = []
    for i in range(3):
        j, k = [x for x in range(3) if x != i]
        alpha.append(mp.mpf(2) / 3 * mp.elliprd(sq[j], sq[k], sq[i]))
    force = [16 * mp.pi / (chi + sq[i] * alpha[i]) for i in range(3)]
    torque = []
    for i in range(3):
        j, k = [x for x in range(3) if x != i]
        torque.append(16 * mp.pi / 3 * (sq[j] + sq[k]) / (sq[j] * alpha[j] + sq[k] * alpha[k]))
    return ax, force + torque


def check():
    _, d = drag([1, 1, 1])
    a = mp.sqrt(mp.mpf(5) / 3)
    assert abs(d[0] - 6 * mp.pi * a) < 1e-30 and abs(d[3] - 8 * mp.pi * a ** 3) < 1e-30


if __name__ == "__main__":
    check()
    for ratios in ([4, 2, 1], [3, 1, 0.98], [3, 2, 1]):
        ax, d = drag(ratios)
        print("semi-axes", ratios, "->", [mp.nstr(a, 10) for a in ax])
        for i in range(6):
            print("  [" + ", ".join(mp.nstr(d[i], 10, strip_zeros=False) if i == j else "0.0" for j in range(6)) + "],")
