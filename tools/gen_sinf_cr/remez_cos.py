# tools/gen_sinf_cr/remez_cos.py — the even polynomial of the double path of
# include/rotkit/detail/sinf_cr.hpp: c2 f^2 + c4 f^4 minimax (absolute error, Remez exchange)
# for cos((pi/32) f) - 1 on |f| <= 0.50005, and its error with the coefficients rounded to double,
# on a grid of 200001 points (the error's derivative is below 2^-36, so between grid points it
# moves by less than 2^-53). Needs python3-mpmath.   python3 tools/gen_sinf_cr/remez_cos.py
import mpmath as mp
mp.mp.prec = 120
a = mp.pi/32
F = mp.mpf('0.50005')
def E(f, c2, c4): return mp.cos(a*f) - 1 - c2*f**2 - c4*f**4
# Remez on f in [0,F] with basis f^2, f^4 : 3 reference points
ref = [F*0.3, F*0.75, F]
for it in range(12):
    # solve c2 f^2 + c4 f^4 + (-1)^i h = cos(a f)-1
    A = mp.matrix([[r**2, r**4, (-1)**i] for i, r in enumerate(ref)])
    b = mp.matrix([mp.cos(a*r)-1 for r in ref])
    c2, c4, h = mp.lu_solve(A, b)
    # find extrema of E on grid
    N = 4000
    pts = [F*k/N for k in range(N+1)]
    vals = [E(p, c2, c4) for p in pts]
    # local extrema
    ext = []
    for k in range(1, N):
        if (vals[k]-vals[k-1])*(vals[k+1]-vals[k]) <= 0: ext.append(pts[k])
    ext.append(F)
    ext = [e for e in ext if e > F/100]
    if len(ext) >= 3: ref = ext[-3:]
    m = max(abs(v) for v in vals)
print("c2", c2, "c4", c4, "h", h, "max", m, "log2", mp.log(m,2))
c2d, c4d = float(c2), float(c4)
print(c2d.hex(), c4d.hex())
# error with rounded coefficients, dense
N = 200000
m2 = max(abs(E(F*k/N, mp.mpf(c2d), mp.mpf(c4d))) for k in range(N+1))
print("rounded max", m2, mp.log(m2, 2))
