"""IPOPT (through CasADi) on the NLPs that Solstice's Radau transcription poses, for iteration
counts to set beside `ipm`'s.

Solstice's Radau is *compressed*: an element's end state is its last collocation point, with no
separate node variable and no continuity equality. ../shared/peers/ocp/brach_casadi.py and
srhale_casadi.py pose the uncompressed form. This script poses both problems compressed and
unscaled beyond what the problem files scale, starting where the files start.

Usage (from the repository root, in the peers' virtual environment):
  python tools/peers/compressed_radau.py brachistochrone 10 100 1000
  python tools/peers/compressed_radau.py srhale 4 8 16 32 75 [--offset] [--no-relax] [--log]

`srhale` takes the reference horizon's guesses (`problems/bench/srhale_horizon_reference.yaml`:
the battery's energy min(E_max, E0 + 3841.05 t), no power shed) and, unless `--offset`, the
file's scaling of the altitude (ref 1000, no offset); N below 75 shortens the horizon to N steps
with its mean energy over N steps. `--no-relax` sets IPOPT's `bound_relax_factor` to 0 (for a
comparison with `ipm` under `optimizer.options: { bound_relax_factor: 0 }`; IPOPT's relaxation
is capped by its `constr_viol_tol`, 1e-4, and `ipm`'s by its `constraint_tolerance`, 1e-8 by
default), and `--log` prints IPOPT's iteration table,
for comparing iterates line by line with `--set optimizer.print_level=5` on the Solstice side.
"""
import json
import math
import os
import sys

import numpy as np
import casadi as ca

PEERS = os.path.join(os.path.dirname(__file__), '..', '..', '..', 'shared', 'peers', 'ocp')
sys.path.insert(0, os.path.abspath(PEERS))
from brach_casadi import colloc_coeffs  # noqa: E402

# IPOPT options beyond the quiet defaults, set from the command line
EXTRA = {}


def brachistochrone(n_el, deg=3):
    """θ in radians, the duration unscaled: CasADi's script's NLP, compressed."""
    g = 9.80665
    tau, C, _ = colloc_coeffs(deg, 'radau')
    xs = ca.SX.sym('s', 3)
    th = ca.SX.sym('th')
    f = ca.Function('f', [xs, th], [ca.vertcat(xs[2] * ca.sin(th), -xs[2] * ca.cos(th),
                                               g * ca.cos(th))])
    tf = ca.SX.sym('tf')
    h = 1.0 / n_el
    w, w0, lbw, ubw, gcon = [tf], [2.0], [0.5], [10.0], []
    th_lo, th_hi = np.deg2rad(0.01), np.deg2rad(179.9)
    x_start = ca.SX.sym('X0', 3)
    w.append(x_start)
    w0 += [0.0, 10.0, 0.0]
    lbw += [0, 10, 0]
    ubw += [0, 10, 0]
    xk = x_start
    for k in range(n_el):
        xc, uc = [], []
        for j in range(deg):
            t = (k + tau[j + 1]) * h
            xkj = ca.SX.sym('X_%d_%d' % (k, j), 3)
            ukj = ca.SX.sym('U_%d_%d' % (k, j))
            xc.append(xkj)
            uc.append(ukj)
            last = k == n_el - 1 and j == deg - 1
            w += [xkj, ukj]
            w0 += [10 * t, 10 - 5 * t, 9.9 * t, np.deg2rad(5 + 95.5 * t)]
            lbw += ([10, 5, -np.inf] if last else [-np.inf] * 3) + [th_lo]
            ubw += ([10, 5, np.inf] if last else [np.inf] * 3) + [th_hi]
        for j in range(1, deg + 1):
            xp = C[0, j] * xk
            for r in range(deg):
                xp = xp + C[r + 1, j] * xc[r]
            gcon.append(h * tf * f(xc[j - 1], uc[j - 1]) - xp)
        xk = xc[-1]
    nlp = {'x': ca.vertcat(*w), 'f': tf, 'g': ca.vertcat(*gcon)}
    solver = ca.nlpsol('S', 'ipopt', nlp, dict({'ipopt.print_level': 0, 'print_time': False,
                                                'ipopt.sb': 'yes'}, **EXTRA))
    sol = solver(x0=np.array(w0), lbx=np.array(lbw), ubx=np.array(ubw), lbg=0, ubg=0)
    return dict(elements=n_el, variables=int(solver.size1_in(0)),
                iterations=int(solver.stats()['iter_count']), tf=float(sol['x'][0]))


def srhale(n_steps, offset=False):
    """The reference horizon of srhale_casadi.py over `n_steps` 15 s steps, compressed."""
    import srhale_casadi as S
    import srhale_model as M
    from srhale_orbit import solve as orbit_solve
    if not offset:
        S.OX_ = np.zeros(7)
    nlp = S.HorizonNLP(N=n_steps)   # uncompressed; its bounds and guess are reused
    if not offset:
        nlp.xlo[2], nlp.xhi[2] = M.H_MIN / 1000.0, M.H_MAX / 1000.0
    orb = orbit_solve()
    x0 = S.to_scaled([orb['R'], 0.0, M.H_MIN, orb['V'], 0.0, math.pi / 2, S.E0_DEFAULT])
    xn_g, xc_g, u_g = nlp.unpack(S.orbit_guess(nlp, orb, S.E0_DEFAULT))
    n, d, ne, he, dt = nlp.N, nlp.deg, nlp.Ne, nlp.he, nlp.dt
    nx, nu = S.NX, S.NU
    tau, C, _, B = S.colloc_coeffs(d, 'radau')
    for j in range(d):
        for k in range(ne):
            t = (k + tau[j + 1]) * he
            xc_g[j][k, 6] = min(M.E_MAX, S.E0_DEFAULT + 3841.053519535296 * t) / S.SX_[6]
    u_g[:, 3] = 0.0
    zs, us = ca.SX.sym('z', nx), ca.SX.sym('u', nu)
    xsi = [zs[i] * S.SX_[i] + S.OX_[i] for i in range(nx)]
    usi = [us[i] * S.SU_[i] for i in range(nu)]
    fsi = M.rhs(xsi, usi, ca)
    fz = ca.vertcat(*[fsi[i] / S.SX_[i] for i in range(nx)])
    etot = (M.e_total(xsi[6], xsi[2]) - M.E_MAX) / 1e6
    rad = zs[0] ** 2 + zs[1] ** 2 - (M.R_MAX / 1000.0) ** 2
    f = ca.Function('f', [zs, us], [fz, etot, rad])
    x_start = ca.SX.sym('X0', nx)
    xc = [ca.SX.sym('Xc%d' % j, nx, ne) for j in range(d)]
    u = ca.SX.sym('U', nu, n)
    F, E, R = f.map(d * ne)(ca.horzcat(*xc), ca.repmat(u, 1, d))
    xk = ca.horzcat(x_start, xc[d - 1][:, :ne - 1])
    coll, obj = [], 0
    for j in range(1, d + 1):
        xp = C[0, j] * xk
        for r in range(d):
            xp = xp + C[r + 1, j] * xc[r]
        coll.append(he * F[:, (j - 1) * ne:j * ne] - xp)
        obj = obj + B[j] * ca.sum2(E[:, (j - 1) * ne:j * ne])
    obj = obj * he / (n * dt)
    g = ca.vertcat(*[ca.vec(c) for c in coll], ca.vec(R))
    w = ca.vertcat(x_start, *[ca.vec(c) for c in xc], ca.vec(u))
    solver = ca.nlpsol('S', 'ipopt', {'x': w, 'f': -obj, 'g': g},
                       dict({'ipopt.print_level': 0, 'print_time': False, 'ipopt.sb': 'yes',
                             'ipopt.max_iter': 3000}, **EXTRA))
    n_coll = nx * ne * d
    lbg = np.concatenate([np.zeros(n_coll), -np.inf * np.ones(g.numel() - n_coll)])
    lo_c, hi_c = np.tile(nlp.xlo, (d, ne, 1)), np.tile(nlp.xhi, (d, ne, 1))
    lbx = np.concatenate([x0] + [lo_c[j].ravel() for j in range(d)] + [np.tile(nlp.ulo, n)])
    ubx = np.concatenate([x0] + [hi_c[j].ravel() for j in range(d)] + [np.tile(nlp.uhi, n)])
    w0 = np.concatenate([xn_g[0]] + [xc_g[j].ravel() for j in range(d)] + [u_g.ravel()])
    sol = solver(x0=np.clip(w0, lbx, ubx), lbx=lbx, ubx=ubx, lbg=lbg, ubg=np.zeros(g.numel()))
    return dict(steps=n_steps, offset=offset, variables=int(w.numel()),
                iterations=int(solver.stats()['iter_count']),
                mean_energy_mj=-float(sol['f']) + M.E_MAX / 1e6)


if __name__ == '__main__':
    which, rest = sys.argv[1], sys.argv[2:]
    offset = '--offset' in rest
    if '--no-relax' in rest:
        EXTRA['ipopt.bound_relax_factor'] = 0.0
    if '--log' in rest:
        EXTRA['ipopt.print_level'] = 5
    sizes = [int(a) for a in rest if not a.startswith('--')]
    for size in sizes:
        out = brachistochrone(size) if which == 'brachistochrone' else srhale(size, offset)
        print(json.dumps(out))
