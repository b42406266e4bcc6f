#!/usr/bin/env python3
"""Independent numerical reference for the planar five-link biped / exoskeleton.

Paper: V. Kumar, Y. V. Hote, "Modeling, Simulation and Control of Lower Limb
Exoskeleton for Walking on a Flat Surface" (Sections II-IV, Table II).

This script is deliberately independent of the paper's printed appendices
(which contain typos) and of the project's Rust code.  Everything is derived
from first principles:

  * the COM kinematics of eq. (2) and the swing tip of eq. (4),
  * the Lagrangian K - P, with D = Hessian of K in theta_dot, C from the
    Christoffel symbols of the first kind, G = dP/dtheta (sympy),
  * the relative-angle transformation q = T theta  (eq. 8, 11),
  * the Section III gait (cubic / quintic polynomials) with the inverse
    kinematics solved by a Newton iteration (NOT eq. 23-29) and the joint
    rates from the leg Jacobians,
  * closed-loop simulations (computed torque control, sliding mode control)
    integrated with fixed-step classic RK4.

Output: src/sim/tests/data/reference.json (relative to the repository root), all
numbers as full-precision doubles (Python's repr, round-trip exact).

Run:  python3 tools/reference.py        (needs sympy and numpy)

Conventions
-----------
theta = (th1..th5) absolute angles from the vertical: stance shank, stance
thigh, torso, swing thigh, swing shank.  Stance-leg links point "up"
(sin th, cos th), swing-leg links point "down" (sin th, -cos th).  Origin at
the stance tip.  All 5x5 matrices are stored as lists of rows.  All angles in
radians unless a key says "_deg".
"""

import json
import math
import os
import sys
import time

import numpy as np
import sympy as sp

T_START = time.time()

# ----------------------------------------------------------------------------
# Parameters (Table II)
# ----------------------------------------------------------------------------
M_NUM = [3.02, 6.50, 44.07, 6.50, 3.02]   # link masses [kg]
L_NUM = [0.37, 0.52, 0.75, 0.52, 0.37]    # link lengths [m]
D_NUM = [0.19, 0.26, 0.38, 0.26, 0.19]    # COM distance from link "end" [m]
I_NUM = [0.28, 1.17, 16.53, 1.17, 0.28]   # inertia about the COM [kg m^2]
G_NUM = 9.8                               # gravity [m/s^2]

# Relative angles q = T theta (eq. 8) and the step-to-step relabeling (eq. 13)
T_MAT = np.array([[1, 0, 0, 0, 0],
                  [1, -1, 0, 0, 0],
                  [0, 1, -1, 0, 0],
                  [0, 0, 1, 1, 0],
                  [0, 0, 0, 1, -1]], dtype=float)
T_INV = np.linalg.inv(T_MAT)          # integer matrix, inverse is exact
T_INV = np.round(T_INV)               # remove any 1e-17 noise
T_INV_T = T_INV.T.copy()
R_MAT = np.array([[1, -1, -1, -1, 1],
                  [0, 0, 0, 0, 1],
                  [0, 0, 0, -1, 0],
                  [0, 0, -1, 0, 0],
                  [0, 1, 0, 0, 0]], dtype=float)


def deg(*vals):
    return np.array([math.radians(v) for v in vals])


def tolist(a):
    """numpy -> nested python floats (JSON friendly, full precision)."""
    return np.asarray(a, dtype=float).tolist()


# ----------------------------------------------------------------------------
# 1. Symbolic model (sympy)
# ----------------------------------------------------------------------------
def build_symbolic_model():
    th = sp.symbols('th1:6', real=True)
    thd = sp.symbols('thd1:6', real=True)
    thdd = sp.symbols('thdd1:6', real=True)
    m = sp.symbols('m1:6', positive=True)
    L = sp.symbols('L1:6', positive=True)
    d = sp.symbols('d1:6', positive=True)
    I = sp.symbols('I1:6', positive=True)
    g = sp.Symbol('g', positive=True)

    up = lambda a: sp.Matrix([sp.sin(a), sp.cos(a)])     # stance links
    down = lambda a: sp.Matrix([sp.sin(a), -sp.cos(a)])  # swing links

    # COM positions, exactly eq. (2)
    hip = L[0] * up(th[0]) + L[1] * up(th[1])
    com = [
        d[0] * up(th[0]),
        L[0] * up(th[0]) + d[1] * up(th[1]),
        hip + d[2] * up(th[2]),
        hip + (L[3] - d[3]) * down(th[3]),
        hip + L[3] * down(th[3]) + (L[4] - d[4]) * down(th[4]),
    ]
    tip = hip + L[3] * down(th[3]) + L[4] * down(th[4])   # eq. (4)

    thv = sp.Matrix(th)
    thdv = sp.Matrix(thd)
    # COM velocities v_i = (d p_i / d theta) theta_dot
    vel = [c.jacobian(thv) * thdv for c in com]

    K = sum(sp.Rational(1, 2) * m[i] * (vel[i].T * vel[i])[0, 0]
            + sp.Rational(1, 2) * I[i] * thd[i] ** 2 for i in range(5))
    P = g * sum(m[i] * com[i][1] for i in range(5))

    # Inertia matrix: Hessian of K in theta_dot
    Dm = sp.hessian(K, thd).applyfunc(lambda e: sp.expand(e))
    Dm = Dm.applyfunc(lambda e: sp.simplify(sp.trigsimp(e)))
    # Christoffel symbols of the first kind
    Cm = sp.zeros(5, 5)
    for i in range(5):
        for j in range(5):
            s = 0
            for k in range(5):
                cijk = sp.Rational(1, 2) * (sp.diff(Dm[i, j], th[k])
                                            + sp.diff(Dm[i, k], th[j])
                                            - sp.diff(Dm[j, k], th[i]))
                s += cijk * thd[k]
            Cm[i, j] = sp.simplify(s)
    Gv = sp.Matrix([sp.diff(P, a) for a in th])

    # Direct Euler-Lagrange equations (independent of the Christoffel
    # construction) for a numerical consistency check:
    #   d/dt(dK/dthd_i) - dK/dth_i + dP/dth_i
    EL = []
    for i in range(5):
        p_i = sp.diff(K, thd[i])
        ddt = sum(sp.diff(p_i, th[j]) * thd[j] + sp.diff(p_i, thd[j]) * thdd[j]
                  for j in range(5))
        EL.append(ddt - sp.diff(K, th[i]) + sp.diff(P, th[i]))
    EL = sp.Matrix(EL)

    params = {}
    for i in range(5):
        params[m[i]] = M_NUM[i]
        params[L[i]] = L_NUM[i]
        params[d[i]] = D_NUM[i]
        params[I[i]] = I_NUM[i]
    params[g] = G_NUM

    num = lambda expr: expr.subs(params)
    f_D = sp.lambdify([th], num(Dm), 'numpy', cse=True)
    f_C = sp.lambdify([th, thd], num(Cm), 'numpy', cse=True)
    f_G = sp.lambdify([th], num(Gv), 'numpy', cse=True)
    f_K = sp.lambdify([th, thd], num(K), 'numpy', cse=True)
    f_P = sp.lambdify([th], num(P), 'numpy', cse=True)
    f_EL = sp.lambdify([th, thd, thdd], num(EL), 'numpy', cse=True)
    f_tip = sp.lambdify([th], num(tip), 'numpy', cse=True)
    f_hip = sp.lambdify([th], num(hip), 'numpy', cse=True)

    # Human-readable symbolic D (upper triangle) for comparison with Rust code
    D_str = {f"D{i+1}{j+1}": str(Dm[i, j]) for i in range(5) for j in range(i, 5)}
    G_str = {f"G{i+1}": str(sp.simplify(Gv[i])) for i in range(5)}

    return dict(D=f_D, C=f_C, G=f_G, K=f_K, P=f_P, EL=f_EL, tip=f_tip,
                hip=f_hip, D_str=D_str, G_str=G_str)


print("building symbolic model ...", flush=True)
MODEL = build_symbolic_model()
print(f"  done in {time.time() - T_START:.1f} s", flush=True)


def D_theta(th):
    return np.array(MODEL['D'](np.asarray(th, float)), dtype=float)


def C_theta(th, thd):
    return np.array(MODEL['C'](np.asarray(th, float), np.asarray(thd, float)), dtype=float)


def G_theta(th):
    return np.array(MODEL['G'](np.asarray(th, float)), dtype=float).reshape(5)


def dyn_q(q, qd):
    """Dq, Cq, Gq in relative coordinates (eq. 11)."""
    th = T_INV @ q
    thd = T_INV @ qd
    Dq = T_INV_T @ D_theta(th) @ T_INV
    Cq = T_INV_T @ C_theta(th, thd) @ T_INV
    Gq = T_INV_T @ G_theta(th)
    return Dq, Cq, Gq


# ----------------------------------------------------------------------------
# 1b. Model reference cases
# ----------------------------------------------------------------------------
def model_case(name, th, thd, tau):
    th, thd, tau = (np.asarray(x, float) for x in (th, thd, tau))
    D = D_theta(th)
    C = C_theta(th, thd)
    G = G_theta(th)
    Dq = T_INV_T @ D @ T_INV
    Cq = T_INV_T @ C @ T_INV
    Gq = T_INV_T @ G
    thdd = np.linalg.solve(D, tau - C @ thd - G)
    K = float(MODEL['K'](th, thd))
    P = float(MODEL['P'](th))
    # consistency checks ------------------------------------------------
    el = np.array(MODEL['EL'](th, thd, thdd), float).reshape(5)
    el_res = float(np.max(np.abs(el - tau)))          # EL(th,thd,thdd) == tau ?
    # skew symmetry of Ddot - 2C  (Ddot by central difference)
    h = 1e-6
    Ddot = (D_theta(th + h * thd) - D_theta(th - h * thd)) / (2 * h)
    N = Ddot - 2 * C
    skew_res = float(np.max(np.abs(N + N.T)))
    # relative-coordinate form of the same forward dynamics
    q = T_MAT @ th
    qd = T_MAT @ thd
    tau_q = T_INV_T @ tau
    qdd = np.linalg.solve(Dq, tau_q - Cq @ qd - Gq)
    q_res = float(np.max(np.abs(T_INV @ qdd - thdd)))
    return {
        "name": name,
        "theta": tolist(th), "theta_dot": tolist(thd), "tau_theta": tolist(tau),
        "q": tolist(q), "q_dot": tolist(qd), "tau_q": tolist(tau_q),
        "D": tolist(D), "C": tolist(C), "G": tolist(G),
        "Dq": tolist(Dq), "Cq": tolist(Cq), "Gq": tolist(Gq),
        "theta_ddot": tolist(thdd), "q_ddot": tolist(qdd),
        "C_theta_dot": tolist(C @ thd), "Cq_q_dot": tolist(Cq @ qd),
        "kinetic_energy": K, "potential_energy": P, "energy": K + P,
        "hip": tolist(MODEL['hip'](th)), "swing_tip": tolist(np.array(MODEL['tip'](th), float).reshape(2)),
        "checks": {
            "euler_lagrange_residual": el_res,
            "Ddot_minus_2C_skew_residual": skew_res,
            "relative_coords_forward_dynamics_residual": q_res,
            "D_symmetry_residual": float(np.max(np.abs(D - D.T))),
            "D_min_eigenvalue": float(np.min(np.linalg.eigvalsh(D))),
        },
    }


Q_INIT = deg(-10, 15, -25, -10, 15)   # paper's initial relative angles
CASES = [
    ("a", T_INV @ Q_INIT, np.zeros(5), np.zeros(5)),
    ("b", [0.1, -0.2, 0.05, 0.3, -0.4], [0.5, -1.0, 0.2, 1.5, -2.0], [1, 2, 3, 4, 5]),
    ("c", [-0.3, 0.4, -0.1, -0.2, 0.6], [-2, 1, 0.5, -1, 3], [0, 0, 0, 0, 0]),
    ("d", [0.7, 1.1, -0.5, 0.9, -1.2], [3, -2, 1, 2, -4], [-5, 10, 0, 2, -1]),
]
model_cases = [model_case(*c) for c in CASES]


def passive_energy_drift(th0, thd0, t_end=0.5, dt=1e-4):
    """Integrate the unforced theta-dynamics with RK4; return the max energy drift."""
    def f(y):
        th, thd = y[:5], y[5:]
        thdd = np.linalg.solve(D_theta(th), -C_theta(th, thd) @ thd - G_theta(th))
        return np.concatenate([thd, thdd])
    y = np.concatenate([th0, thd0]).astype(float)
    E0 = float(MODEL['K'](y[:5], y[5:]) + MODEL['P'](y[:5]))
    drift = 0.0
    for _ in range(int(round(t_end / dt))):
        k1 = f(y); k2 = f(y + dt / 2 * k1); k3 = f(y + dt / 2 * k2); k4 = f(y + dt * k3)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        E = float(MODEL['K'](y[:5], y[5:]) + MODEL['P'](y[:5]))
        drift = max(drift, abs(E - E0))
    return E0, drift


E0_c, drift_c = passive_energy_drift(np.array(CASES[2][1], float), np.array(CASES[2][2], float))
print(f"  passive energy drift (case c, 0.5 s, dt=1e-4): {drift_c:.3e} J (E0={E0_c:.6f})")

# ----------------------------------------------------------------------------
# 2. Gait (Section III), IK by Newton iteration, rates from Jacobians
# ----------------------------------------------------------------------------
TC = 1.0
X_HIP = 0.284011
H_HIP = 0.835659
L_SL = 4 * X_HIP
H_F = 0.05
T_F = 0.5
X_F = 0.0


def poly_fit(conds, order):
    """Solve for polynomial coefficients (ascending powers) from a list of
    (derivative_order, time, value) conditions."""
    n = order + 1
    A = np.zeros((len(conds), n))
    b = np.zeros(len(conds))
    for r, (k, t, v) in enumerate(conds):
        for p in range(k, n):
            A[r, p] = math.factorial(p) / math.factorial(p - k) * t ** (p - k)
        b[r] = v
    return np.linalg.solve(A, b)


def poly_eval(c, t, k=0):
    """k-th derivative of the polynomial with ascending coefficients c at t."""
    s = 0.0
    for p in range(k, len(c)):
        s += c[p] * math.factorial(p) / math.factorial(p - k) * t ** (p - k)
    return s


CX_SL = poly_fit([(0, 0.0, -L_SL / 2), (0, TC, L_SL / 2), (1, 0.0, 0.0), (1, TC, 0.0)], 3)
CY_SL = poly_fit([(0, 0.0, 0.0), (0, TC, 0.0), (1, 0.0, 0.0), (1, TC, 0.0),
                  (0, T_F, H_F), (1, T_F, 0.0)], 5)
CX_HIP = poly_fit([(0, 0.0, -X_HIP), (0, TC, X_HIP), (1, 0.0, 0.0), (1, TC, 0.0)], 3)
XF_RESIDUAL = poly_eval(CX_SL, T_F) - X_F   # fifth X condition, should be ~0


def cartesian(t):
    """Hip and swing-tip position, velocity, acceleration at time t."""
    hip = np.array([[poly_eval(CX_HIP, t, k) for k in range(3)],
                    [H_HIP, 0.0, 0.0]])          # rows: x, y ; cols: p, v, a
    tip = np.array([[poly_eval(CX_SL, t, k) for k in range(3)],
                    [poly_eval(CY_SL, t, k) for k in range(3)]])
    return hip, tip


def two_link(a, b, la, lb, sy):
    """Planar 2-link chain r = la*u(a) + lb*u(b) with u(x) = (sin x, sy*cos x).
    Returns r, Jacobian d r / d(a,b), and the 'Jdot*rate' helper."""
    r = np.array([la * math.sin(a) + lb * math.sin(b),
                  sy * (la * math.cos(a) + lb * math.cos(b))])
    J = np.array([[la * math.cos(a), lb * math.cos(b)],
                  [-sy * la * math.sin(a), -sy * lb * math.sin(b)]])
    return r, J


def two_link_jdot_rate(a, b, ad, bd, la, lb, sy):
    """Jdot @ (ad, bd) for the chain of two_link (the centripetal term)."""
    return np.array([-la * math.sin(a) * ad ** 2 - lb * math.sin(b) * bd ** 2,
                     -sy * (la * math.cos(a) * ad ** 2 + lb * math.cos(b) * bd ** 2)])


def newton_ik(target, la, lb, sy, guess, tol=1e-15, maxit=60):
    x = np.array(guess, float)
    for it in range(maxit):
        r, J = two_link(x[0], x[1], la, lb, sy)
        res = r - target
        dx = np.linalg.solve(J, -res)
        x = x + dx
        if np.max(np.abs(dx)) < tol:
            break
    r, _ = two_link(x[0], x[1], la, lb, sy)
    return x, float(np.max(np.abs(r - target))), it + 1


def knee_forward_guess(target, sy):
    """Initial guess with the knee on the +x side of the hip-foot line.
    The line angle phi is measured like the link angles of the chain
    (direction (sin phi, sy*cos phi)); the first link is rotated forward
    (+) and the second backward (-) which puts the knee in front."""
    phi = math.atan2(target[0], sy * target[1])
    return [phi + 0.4, phi - 0.4]


def knee_side(p_start, knee, p_end):
    """>0 if the knee lies on the +x side of the line p_start -> p_end
    (evaluated at the knee's height)."""
    s = (knee[1] - p_start[1]) / (p_end[1] - p_start[1])
    x_line = p_start[0] + s * (p_end[0] - p_start[0])
    return knee[0] - x_line


def gait_point(t):
    """Desired theta, q, q_dot, q_ddot at time t."""
    hip, tip = cartesian(t)
    L1, L2, L4, L5 = L_NUM[0], L_NUM[1], L_NUM[3], L_NUM[4]
    # stance leg: foot (0,0) -> knee -> hip, links pointing up (sy = +1)
    tgt_s = hip[:, 0]
    g_s = knee_forward_guess(tgt_s, +1)
    (th1, th2), res_s, it_s = newton_ik(tgt_s, L1, L2, +1, g_s)
    # swing leg: hip -> knee -> tip, links pointing down (sy = -1)
    tgt_w = tip[:, 0] - hip[:, 0]
    g_w = knee_forward_guess(tgt_w, -1)
    (th4, th5), res_w, it_w = newton_ik(tgt_w, L4, L5, -1, g_w)
    th3 = 0.0

    # knee direction checks
    knee_s = np.array([L1 * math.sin(th1), L1 * math.cos(th1)])
    side_s = knee_side(np.zeros(2), knee_s, hip[:, 0])
    knee_w = hip[:, 0] + np.array([L4 * math.sin(th4), -L4 * math.cos(th4)])
    side_w = knee_side(hip[:, 0], knee_w, tip[:, 0])

    # rates: J thd = pdot ; J thdd = pddot - Jdot thd
    _, Js = two_link(th1, th2, L1, L2, +1)
    _, Jw = two_link(th4, th5, L4, L5, -1)
    v_s = hip[:, 1]
    v_w = tip[:, 1] - hip[:, 1]
    th1d, th2d = np.linalg.solve(Js, v_s)
    th4d, th5d = np.linalg.solve(Jw, v_w)
    a_s = hip[:, 2] - two_link_jdot_rate(th1, th2, th1d, th2d, L1, L2, +1)
    a_w = (tip[:, 2] - hip[:, 2]) - two_link_jdot_rate(th4, th5, th4d, th5d, L4, L5, -1)
    th1dd, th2dd = np.linalg.solve(Js, a_s)
    th4dd, th5dd = np.linalg.solve(Jw, a_w)

    th = np.array([th1, th2, th3, th4, th5])
    thd = np.array([th1d, th2d, 0.0, th4d, th5d])
    thdd = np.array([th1dd, th2dd, 0.0, th4dd, th5dd])
    info = dict(ik_residual=max(res_s, res_w), newton_iters=max(it_s, it_w),
                knee_side_stance=side_s, knee_side_swing=side_w,
                hip=hip, tip=tip)
    return th, thd, thdd, info


def q_desired(t):
    th, thd, thdd, info = gait_point(t)
    return T_MAT @ th, T_MAT @ thd, T_MAT @ thdd, th, info


GAIT_TIMES = [0.0, 0.1, 0.25, 0.5, 0.73, 1.0]
gait_samples = []
for t in GAIT_TIMES:
    q, qd, qdd, th, info = q_desired(t)
    # forward-kinematics check through the symbolic model (eq. 4 and the hip)
    tip_fk = np.array(MODEL['tip'](th), float).reshape(2)
    hip_fk = np.array(MODEL['hip'](th), float).reshape(2)
    fk_res = max(np.max(np.abs(tip_fk - info['tip'][:, 0])),
                 np.max(np.abs(hip_fk - info['hip'][:, 0])))
    # finite-difference check of the rates (central, h = 1e-5)
    h = 1e-5
    if 0.0 < t < TC:
        qp = q_desired(t + h)[0]; qm = q_desired(t - h)[0]
        fd_v = (qp - qm) / (2 * h)
        fd_a = (qp - 2 * q + qm) / h ** 2
    else:   # one-sided near the ends: 2nd-order forward/backward formulas
        s = 1.0 if t == 0.0 else -1.0
        q1 = q_desired(t + s * h)[0]; q2 = q_desired(t + 2 * s * h)[0]
        q3 = q_desired(t + 3 * s * h)[0]
        fd_v = s * (-3 * q + 4 * q1 - q2) / (2 * h)
        fd_a = (2 * q - 5 * q1 + 4 * q2 - q3) / h ** 2
    hip, tip = info['hip'], info['tip']
    gait_samples.append({
        "t": t,
        "X_SL": tip[0, 0], "Xdot_SL": tip[0, 1], "Xddot_SL": tip[0, 2],
        "Y_SL": tip[1, 0], "Ydot_SL": tip[1, 1], "Yddot_SL": tip[1, 2],
        "X_hip": hip[0, 0], "Xdot_hip": hip[0, 1], "Xddot_hip": hip[0, 2],
        "Y_hip": hip[1, 0],
        "theta_d": tolist(th),
        "q_d": tolist(q), "qdot_d": tolist(qd), "qddot_d": tolist(qdd),
        "q_d_deg": [math.degrees(v) for v in q],
        "checks": {
            "ik_residual": info['ik_residual'],
            "fk_residual_vs_symbolic_model": float(fk_res),
            "knee_side_stance_m": info['knee_side_stance'],
            "knee_side_swing_m": info['knee_side_swing'],
            "qdot_fd_max_diff": float(np.max(np.abs(fd_v - qd))),
            "qddot_fd_max_diff": float(np.max(np.abs(fd_a - qdd))),
        },
    })

q0_d = np.array(gait_samples[0]["q_d"])
qT_d = np.array(gait_samples[-1]["q_d"])
period_res = R_MAT @ qT_d - q0_d
# also the knee direction over a dense grid (every 1 ms)
min_side_s = min(q_desired(k * 1e-3)[4]['knee_side_stance'] for k in range(1001))
min_side_w = min(q_desired(k * 1e-3)[4]['knee_side_swing'] for k in range(1001))

gait = {
    "params": {"T_c": TC, "x_hip": X_HIP, "H_hip": H_HIP, "L_SL": L_SL,
               "H_F": H_F, "T_F": T_F, "X_F": X_F},
    "coeffs_ascending": {"X_SL": tolist(CX_SL), "Y_SL": tolist(CY_SL),
                         "X_hip": tolist(CX_HIP)},
    "X_SL_at_T_F_minus_X_F": XF_RESIDUAL,
    "X_F_condition_met": bool(abs(XF_RESIDUAL) < 1e-12),
    "samples": gait_samples,
    "periodicity": {
        "R": tolist(R_MAT),
        "R_q_d_Tc": tolist(R_MAT @ qT_d),
        "q_d_0": tolist(q0_d),
        "residual_R_q_d_Tc_minus_q_d_0": tolist(period_res),
        "max_abs_residual": float(np.max(np.abs(period_res))),
        "holds": bool(np.max(np.abs(period_res)) < 1e-9),
    },
    "knee_forward_min_margin_m": {"stance": min_side_s, "swing": min_side_w},
    "paper_initial_q_minus_q_d_0": tolist(Q_INIT - q0_d),
}

# ----------------------------------------------------------------------------
# 3./4. Closed-loop simulations
# ----------------------------------------------------------------------------
DT = 1e-3
N_STEPS = 1000
KP, KD = 100.0, 20.0
LAM, K_SMC, PHI = 10.0, 20.0, 1.0

# The desired trajectory is only ever needed at the RK4 stage times
# t_k, t_k + dt/2, t_k + dt, i.e. on the half-step grid j*dt/2 (j = 0..2000).
# (j*(dt/2) == k*dt exactly for j = 2k; for odd j it may differ from
# k*dt + dt/2 by one ulp, which is irrelevant.)
print("precomputing desired trajectory on the half-step grid ...", flush=True)
DES = []
for j in range(2 * N_STEPS + 1):
    th, thd, thdd, info = gait_point(j * (DT / 2))
    DES.append((T_MAT @ th, T_MAT @ thd, T_MAT @ thdd))


def sgn(x):
    return np.sign(x)          # sign(0) = 0


def sat(x):
    return np.clip(x, -1.0, 1.0)


def make_rhs(controller, disturbed, solve_mode="solve"):
    """Right-hand side of the closed loop. State y = [q(5), qdot(5), z(5)],
    z = integral of e (only used by the SMC but always integrated).
    Returns f(j, y) -> (ydot, tau) with j the half-step index of the time."""
    def f(j, y):
        t = j * (DT / 2)
        q, qd, z = y[0:5], y[5:10], y[10:15]
        qdes, qdes_d, qdes_dd = DES[j]
        e = q - qdes
        ed = qd - qdes_d
        Dq, Cq, Gq = dyn_q(q, qd)
        if controller == "ctc":
            tau = Dq @ (qdes_dd - KD * ed - KP * e) + Cq @ qd + Gq
        else:
            s = ed + 2 * LAM * e + LAM ** 2 * z
            sw = sat(s / PHI) if controller == "smc_sat" else sgn(s)
            tau = Dq @ (qdes_dd - 2 * LAM * ed - LAM ** 2 * e) + Cq @ qd + Gq - K_SMC * sw
        dist = 10.0 * math.sin(6 * math.pi * t) * sgn(qd) if disturbed else np.zeros(5)
        rhs = tau + dist - Cq @ qd - Gq
        if solve_mode == "solve":
            qdd = np.linalg.solve(Dq, rhs)
        else:   # alternative evaluation order, used only for a sensitivity probe
            qdd = np.linalg.inv(Dq) @ rhs
        return np.concatenate([qd, qdd, e]), tau
    return f


def simulate(controller, disturbed, solve_mode="solve"):
    f = make_rhs(controller, disturbed, solve_mode)
    y = np.concatenate([Q_INIT, np.zeros(5), np.zeros(5)])
    Q = np.zeros((N_STEPS + 1, 5)); E = np.zeros_like(Q); TAU = np.zeros_like(Q)
    QD = np.zeros_like(Q)
    for k in range(N_STEPS + 1):
        j = 2 * k
        k1, tau = f(j, y)
        Q[k] = y[0:5]; QD[k] = y[5:10]; E[k] = y[0:5] - DES[j][0]; TAU[k] = tau
        if k == N_STEPS:
            break
        k2, _ = f(j + 1, y + DT / 2 * k1)
        k3, _ = f(j + 1, y + DT / 2 * k2)
        k4, _ = f(j + 2, y + DT * k3)
        y = y + DT / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return Q, QD, E, TAU


SAMPLE_T = [0.0, 0.1, 0.5, 1.0]


def summarize(Q, QD, E, TAU):
    out = {"samples": []}
    for t in SAMPLE_T:
        k = int(round(t / DT))
        out["samples"].append({"t": k * DT, "q": tolist(Q[k]), "q_dot": tolist(QD[k]),
                               "e": tolist(E[k]), "tau_q": tolist(TAU[k])})
    out["max_abs_tau"] = tolist(np.max(np.abs(TAU), axis=0))
    out["max_abs_e"] = tolist(np.max(np.abs(E), axis=0))
    out["rms_e"] = tolist(np.sqrt(np.mean(E ** 2, axis=0)))
    return out


print("simulating CTC (case 1) ...", flush=True)
Qc, QDc, Ec, TAUc = simulate("ctc", False)
ctc1 = summarize(Qc, QDc, Ec, TAUc)
# Analytic check: with the exact model and qdot_d(0) = 0 the error obeys
# e'' + 20 e' + 100 e = 0  =>  e(t) = e0 (1 + 10 t) exp(-10 t) + edot0 t exp(-10 t)
e0 = Ec[0]
edot0 = np.zeros(5) - DES[0][1]
tgrid = np.arange(N_STEPS + 1) * DT
E_an = (np.outer((1 + 10 * tgrid) * np.exp(-10 * tgrid), e0)
        + np.outer(tgrid * np.exp(-10 * tgrid), edot0))
ctc1["checks"] = {"max_abs_e_minus_analytic": float(np.max(np.abs(Ec - E_an))),
                  "e0": tolist(e0), "edot0": tolist(edot0)}
ctc1["settings"] = {"Kp": KP, "Kd": KD, "dt": DT, "integrator": "RK4",
                    "q_init": tolist(Q_INIT), "qdot_init": [0.0] * 5}

dist_out = {"settings": {"disturbance": "10*sin(6*pi*t)*sign(qdot_i), sign(0)=0, plant side",
                         "ctc": {"Kp": KP, "Kd": KD},
                         "smc": {"lambda": LAM, "k": K_SMC, "phi": PHI,
                                 "surface": "edot + 2*lam*e + lam^2*int(e)"},
                         "dt": DT, "integrator": "RK4 (integral of e as extra state)"}}
runs = {}
for name in ("ctc", "smc_sat", "smc_sign"):
    print(f"simulating {name} with disturbance ...", flush=True)
    runs[name] = simulate(name, True)
    dist_out[name] = summarize(*runs[name])

# Sensitivity probe: re-run with inv(Dq) @ rhs instead of solve(Dq, rhs).
# The differences are pure floating-point rounding amplified by the
# discontinuous sign() terms; they show how closely another implementation
# can be expected to agree.
print("sensitivity probe (inv instead of solve) ...", flush=True)
sens = {}
for name in ("ctc", "smc_sat", "smc_sign"):
    Q2, QD2, E2, TAU2 = simulate(name, True, solve_mode="inv")
    Q1, QD1, E1, TAU1 = runs[name]
    sens[name] = {
        "max_abs_q_diff": float(np.max(np.abs(Q2 - Q1))),
        "max_abs_tau_diff": float(np.max(np.abs(TAU2 - TAU1))),
        "rms_e_diff": float(np.max(np.abs(np.sqrt(np.mean(E2 ** 2, 0)) - np.sqrt(np.mean(E1 ** 2, 0))))),
        "max_abs_tau_summary_diff": float(np.max(np.abs(np.max(np.abs(TAU2), 0) - np.max(np.abs(TAU1), 0)))),
    }
dist_out["rounding_sensitivity"] = sens

# ----------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------
result = {
    "meta": {
        "generator": "tools/reference.py (sympy %s, numpy %s, python %s)"
                     % (sp.__version__, np.__version__, sys.version.split()[0]),
        "paper": "Kumar & Hote, Modeling, Simulation and Control of Lower Limb Exoskeleton for Walking on a Flat Surface",
        "notes": [
            "Derived from eq. (2)/(4) kinematics and the Lagrangian; appendix entries not used.",
            "Matrices are lists of rows. Angles in radians.",
            "q = T theta; Dq = T^-T D T^-1, Cq = T^-T C T^-1, Gq = T^-T G; tau_theta = T^T tau_q.",
            "Simulation grid t_k = k*dt, k = 0..1000; stage times t_k + dt/2, t_k + dt.",
            "tau samples are the controller output at the grid state (RK4 stage 1).",
        ],
    },
    "params": {"m": M_NUM, "L": L_NUM, "d": D_NUM, "I": I_NUM, "g": G_NUM},
    "T": tolist(T_MAT), "T_inv": tolist(T_INV),
    "symbolic": {"D": MODEL['D_str'], "G": MODEL['G_str']},
    "model_cases": model_cases,
    "model_checks": {"passive_rk4_energy_drift_case_c": {"t_end": 0.5, "dt": 1e-4,
                                                         "E0": E0_c, "max_abs_drift": drift_c}},
    "gait": gait,
    "ctc_case1": ctc1,
    "smc_vs_ctc_disturbed": dist_out,
}

here = os.path.dirname(os.path.abspath(__file__))
out_path = os.path.join(here, "..", "src", "sim", "tests", "data", "reference.json")
os.makedirs(os.path.dirname(out_path), exist_ok=True)
with open(out_path, "w") as fh:
    json.dump(result, fh, indent=1)
    fh.write("\n")

# ----------------------------------------------------------------------------
# Summary
# ----------------------------------------------------------------------------
np.set_printoptions(precision=6, suppress=True, linewidth=120)
print("\n=== summary ===")
print("D(theta) at case a:\n", np.array(model_cases[0]["D"]))
for c in model_cases:
    print(f"case {c['name']}: energy={c['energy']:.12g}  theta_ddot={np.array(c['theta_ddot'])}  "
          f"EL res={c['checks']['euler_lagrange_residual']:.1e}  skew res={c['checks']['Ddot_minus_2C_skew_residual']:.1e}")
print(f"X_SL(T_F) - X_F = {XF_RESIDUAL:.3e}")
print("q_d(0)  [deg]:", np.degrees(q0_d))
print("q_d(Tc) [deg]:", np.degrees(qT_d))
print(f"periodicity |R q_d(Tc) - q_d(0)| = {gait['periodicity']['max_abs_residual']:.3e}")
print(f"knee-forward margins (min over 1 ms grid): stance {min_side_s:.4f} m, swing {min_side_w:.4f} m")
print("CTC case 1: rms e", np.array(ctc1["rms_e"]), " max|tau|", np.array(ctc1["max_abs_tau"]))
print(f"  |e - analytic| = {ctc1['checks']['max_abs_e_minus_analytic']:.2e}")
for name in ("ctc", "smc_sat", "smc_sign"):
    d = dist_out[name]
    print(f"disturbed {name:8s}: rms e {np.array(d['rms_e'])}  max|e| {np.array(d['max_abs_e'])}  "
          f"max|tau| {np.array(d['max_abs_tau'])}")
for name, s in sens.items():
    print(f"  rounding sensitivity {name:8s}: max|dq| {s['max_abs_q_diff']:.1e}  max|dtau| {s['max_abs_tau_diff']:.1e}")
print(f"wrote {os.path.normpath(out_path)}  ({time.time() - T_START:.1f} s)")
