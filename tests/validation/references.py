"""The validations' expected values, written here from the published formulas so that they do
not come from coupling/core, the code under test:

- Ergun (1952), Chem. Eng. Prog. 48, 89: the pressure gradient of a packed bed,
  -dp/dz = 150 mu (1 - eps)^2 U / (eps^3 d^2) + 1.75 rho (1 - eps) U^2 / (eps^3 d)   (V4);
- a single sphere settling from rest in still gas (V6, SPEC section 3, model A):
  m dw/dt = (rho_p - rho_f) V g - F_D(w), F_D = C_D rho_f (pi d^2 / 4) w^2 / 2 with the
  Dallavalle (1948) C_D = (0.63 + 4.8 / sqrt(Re))^2, Re = rho_f d w / mu: Di Felice's (1994)
  drag at voidage 1, where his voidage function eps^(-chi) is 1; integrated by scipy's
  adaptive Runge-Kutta (solve_ivp) to 1e-10.
"""
import math


def ergun_gradient(d, rho, mu, eps, U):
    """Ergun's packed-bed pressure gradient (Pa/m) at voidage ``eps``, superficial speed ``U``."""
    return (150.0 * mu * (1.0 - eps) ** 2 * U / (eps ** 3 * d ** 2)
            + 1.75 * rho * (1.0 - eps) * U ** 2 / (eps ** 3 * d))


def dallavalle_drag(d, rho_f, mu, w):
    """The drag (N) on a sphere moving at ``w`` through still gas, Dallavalle's C_D."""
    if w <= 0.0:
        return 0.0
    reynolds = rho_f * d * w / mu
    cd = (0.63 + 4.8 / math.sqrt(reynolds)) ** 2
    return 0.5 * cd * rho_f * math.pi * d ** 2 / 4.0 * w ** 2


def terminal_speed(d, rho_p, rho_f, mu, g):
    """The speed (m/s) where the drag carries the net weight (rho_p - rho_f) V g (bisection)."""
    net_weight = (rho_p - rho_f) * math.pi / 6.0 * d ** 3 * g
    lo, hi = 0.0, 1.0
    while dallavalle_drag(d, rho_f, mu, hi) < net_weight:
        hi *= 2.0
    while hi - lo > 1e-14 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if dallavalle_drag(d, rho_f, mu, mid) < net_weight else (lo, mid)
    return 0.5 * (lo + hi)


def settling_history(d, rho_p, rho_f, mu, g, times):
    """The settling speed w(t) (m/s, downwards) at ``times``, from rest at t = 0."""
    from scipy.integrate import solve_ivp
    volume = math.pi / 6.0 * d ** 3
    mass, net_weight = rho_p * volume, (rho_p - rho_f) * volume * g
    solution = solve_ivp(lambda t, w: [(net_weight - dallavalle_drag(d, rho_f, mu, w[0])) / mass],
                         (0.0, max(times)), [0.0], t_eval=sorted(times), rtol=1e-10, atol=1e-12)
    return dict(zip(solution.t, solution.y[0]))
