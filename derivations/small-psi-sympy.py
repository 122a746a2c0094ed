"""Symbolic checks behind derivations/small-psi.md (section 5 of the paper).

Run: python3 derivations/small-psi-sympy.py   (sympy ≥ 1.12; ~1 min)
Each check prints OK or raises AssertionError.
"""
import sympy as sp

def ok(name, expr):
    assert sp.simplify(expr) == 0, (name, sp.simplify(expr))
    print("OK", name)

# 1. cos ψ = ς√(1 − ε²) = ς(1 − ε²/2 − ε⁴/8 + …): the ε² term of (sys-smallpsi)
eps = sp.symbols('epsilon', positive=True)
ok("cos psi expansion", sp.series(sp.sqrt(1 - eps**2), eps, 0, 5).removeO() - (1 - eps**2/2 - eps**4/8))

# 2. A is the compression of M22 to span(β1, β2), det A = σ1σ2 cos ι, and
#    det(a²I + A²) = (det A)² + a² tr A² + a⁴ for any 2×2 A.
m11, m12, m13, m22, m23, m33 = sp.symbols('m11 m12 m13 m22 m23 m33', real=True)
M = sp.Matrix([[m11, m12, m13], [m12, m22, m23], [m13, m23, m33]])
b0 = sp.Matrix([0, 0, 1])                    # β0 = e3 (any frame: invariants only)
cross = lambda v: sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
P = M * cross(b0)
# for any orthonormal (b1, b2) of the plane with b1 × b2 = β0, Pb1 = M b2, Pb2 = −M b1:
b1, b2 = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0])
ok("P b1 = M b2", (P * b1 - M * b2).norm())
ok("P b2 = -M b1", (P * b2 + M * b1).norm())
bp = lambda i, j: (i.T * P * j)[0]
A = sp.Matrix([[-bp(b1, b2), bp(b1, b1)], [-bp(b2, b2), bp(b2, b1)]])     # as printed
ok("A = compression of M22", (A - M[:2, :2]).norm())
G = P.T * P                                   # σ1²σ2² = 2nd elementary symmetric fn of PᵀP
s1s2_sq = sum(G.extract([i, j], [i, j]).det() for i, j in [(0, 1), (0, 2), (1, 2)])
Minv_b0 = M.inv() * b0
cos_iota_sq = (b0.T * Minv_b0)[0]**2 / (Minv_b0.T * Minv_b0)[0]
ok("det A² = (σ1σ2 cos ι)²", sp.factor(A.det()**2 - s1s2_sq * cos_iota_sq))
a = sp.symbols('a', positive=True)
X = sp.Matrix(2, 2, sp.symbols('x11 x12 x21 x22'))
ok("det(a²I + X²) = det(X)² + a² tr X² + a⁴ (any 2×2)",
   sp.expand((a**2 * sp.eye(2) + X * X).det() - (X.det()**2 + a**2 * (X * X).trace() + a**4)))
ok("β1·PPᵀβ1 + β2·PPᵀβ2 = tr A²", sp.expand((b1.T * P * P.T * b1)[0] + (b2.T * P * P.T * b2)[0] - (A * A).trace()))

# 3. The first-order circle, exactly: Qᵀm⊥ = ε R3ᵀ(φ)[−u2, ς u1] with
#    u = M1 v + M2 w, M1 = −a(a²+A²)⁻¹A, M2 = −(a²+A²)⁻¹A² (A symmetric).
p, q, s = sp.symbols('p q s', real=True)
A = sp.Matrix([[p, q], [q, s]])
K = (a**2 * sp.eye(2) + A * A).inv()
M1, M2 = -a * K * A, -K * A * A
D = sp.factor((a**2 * sp.eye(2) + A * A).det())
E = sp.symbols('E')                           # E = e^{iφ}
c, sn = (E + 1/E) / 2, (E - 1/E) / (2 * sp.I)
trA2, detA, trA = (A * A).trace(), A.det(), A.trace()
c4 = (p - s)**2 + 4 * q**2                    # (λ1 − λ2)²
for vs in (1, -1):
    v, w = sp.Matrix([vs * c, sn]), sp.Matrix([-vs * sn, c])
    u = M1 * v + M2 * w
    U = sp.Matrix([-u[1], vs * u[0]])
    Rt = sp.Matrix([[c, sn], [-sn, c]])
    z = sp.expand(sp.simplify(((Rt * U)[0] + sp.I * (Rt * U)[1]) * D))
    coeff = {k: sp.simplify(z.coeff(E, k)) for k in range(-3, 4)}
    assert all(coeff[k] == 0 for k in (-3, -1, 1, 2, 3)), coeff   # z = z0 + z_{−2} e^{−2iφ}: a circle
    centre = coeff[0] / D
    ok(f"centre x (ς={vs}) = (2(det A)² + a² tr A²)/(2 det)", sp.re(centre) - (2 * detA**2 + a**2 * trA2) / (2 * D))
    ok(f"centre y (ς={vs}) = −a(a² + det A) tr A/(2 det)", sp.im(centre) + a * (a**2 + detA) * trA / (2 * D))
    r2 = sp.simplify(coeff[-2] * sp.conjugate(coeff[-2]) / D**2)
    ok(f"radius² (ς={vs}) = a² c4 /(4 det)", r2 - a**2 * c4 / (4 * D))
    # in the printed form r = εa√(c0 + c1 a + … + c4 a⁴)/(2 det): c0 = det A² c4, c1 = c3 = 0, c2 = tr A² c4
    ok(f"c-polynomial (ς={vs})", sp.expand(4 * D**2 * r2 / a**2 - (detA**2 * c4 + trA2 * c4 * a**2 + c4 * a**4)))

# 4. The printed c2 on a swimmer with A diagonal and β0·Pβ2 = 0 (the helix):
#    S = σ1² + σ2² − (Pβ1·β0)² − (Pβ2·β0)² = tr A², c2(printed) = −2 det A c4 + S²,
#    which exceeds the true c2 = tr A² c4 by 4 (det A)².
l1, l2 = sp.symbols('lambda1 lambda2', positive=True)
c4d, Sd, dd = (l1 - l2)**2, l1**2 + l2**2, l1 * l2
ok("printed c2 − true c2 = 4 det A² (diagonal A)", sp.expand((-2 * dd * c4d + Sd**2) - Sd * c4d - 4 * dd**2))
print("all checks passed")
