"""Analytic results of SPEC section 2's contact law (linear spring-dashpot normal force,
tangential spring with the same dashpot coefficient), for check.py's references.

LIGGGHTS' hooke/stiffness takes gamman and gammat per unit effective mass: the normal force is
k_n delta - m_eff gamman v_n, the tangential one -k_t xi - m_eff gammat u (u: the contact
point's tangential velocity, xi its integral). SPEC: restitution e for every pair, from the
pair's own effective mass (m/2 for two equal beads, m against a wall), and gammat = gamman.

Normal motion, per unit mass: delta'' + 2 beta delta' + w0^2 delta = 0, w0^2 = k_n/m_eff,
beta = gamman/2. It rebounds after t_c = pi / sqrt(w0^2 - beta^2) with
    e = exp(-beta t_c) = exp(-pi beta / sqrt(w0^2 - beta^2)),
so for a given e: beta = w0 a / sqrt(1 + a^2), a = -ln(e)/pi.

Tangential motion of a sphere on a wall without sliding: the contact point's velocity u obeys
    m_t u' = F_t,  m_t = m / (1 + m R^2 / I) = 2/7 m (solid sphere, I = 2/5 m R^2),
since F_t changes v_t by F_t/m and the rotation's R omega by R^2 F_t / I. With F_t = -k_t xi
- c u, c = m_eff gammat (the absolute dashpot), xi' = u, xi(0) = 0, u(0) = u0:
    m_t xi'' + c xi' + k_t xi = 0,  b = c / (2 m_t),  wt^2 = k_t / m_t,
    under-damped (b < wt), s = sqrt(wt^2 - b^2): u/u0 = exp(-b t) (cos s t - b/s sin s t)
    critical      (b = wt):                      u/u0 = exp(-b t) (1 - b t)
    over-damped   (b > wt), s = sqrt(b^2 - wt^2): u/u0 = exp(-b t) (cosh s t - b/s sinh s t)
and the tangential spring acts for as long as the normal contact lasts, t = t_c. The ratio
u(t_c)/u0 is the tangential "restitution" of the contact point (negative: it reverses).
"""
import math


def bead_mass(d, rho):
    return rho * math.pi * d ** 3 / 6.0


def normal(e, kn, meff):
    """(w0, beta, gamman per unit mass, t_c) of the linear spring-dashpot with restitution e."""
    a = -math.log(e) / math.pi
    w0 = math.sqrt(kn / meff)
    beta = w0 * a / math.sqrt(1.0 + a * a)
    return w0, beta, 2.0 * beta, math.pi / math.sqrt(w0 * w0 - beta * beta)


def gamman(e, kn, d, rho, wall=1):
    """gamman (1/s, per unit effective mass) for restitution e of a bead on a wall (wall=1)
    or of two equal beads (wall=0)."""
    m = bead_mass(d, rho)
    return normal(e, kn, m if wall else m / 2.0)[2]


def damped_velocity_ratio(b, w, t):
    """u(t)/u(0) of x'' + 2 b x' + w^2 x = 0 started at x = 0, x' = u(0)."""
    if abs(b - w) <= 1e-12 * w:
        return math.exp(-b * t) * (1.0 - b * t)
    if b < w:
        s = math.sqrt(w * w - b * b)
        return math.exp(-b * t) * (math.cos(s * t) - b / s * math.sin(s * t))
    s = math.sqrt(b * b - w * w)
    return math.exp(-b * t) * (math.cosh(s * t) - b / s * math.sinh(s * t))


def tangential_ratio(e, kn, kt, d, rho):
    """u(t_c)/u(0) of a solid sphere's contact point in a sticking oblique impact on a wall,
    with SPEC's law: gamman from restitution e with m_eff = m, gammat = gamman."""
    m = bead_mass(d, rho)
    R = d / 2.0
    inertia = 0.4 * m * R * R
    _, _, gn, tc = normal(e, kn, m)
    c = m * gn                       # absolute tangential dashpot: m_eff gammat, gammat = gamman
    mt = m / (1.0 + m * R * R / inertia)
    return damped_velocity_ratio(c / (2.0 * mt), math.sqrt(kt / mt), tc)


if __name__ == "__main__":
    d, rho, kn, kt, e = 580e-6, 1556.0, 1000.0, 285.7, 0.9
    m = bead_mass(d, rho)
    for name, meff in (("bead-bead", m / 2), ("bead-wall", m)):
        w0, beta, gn, tc = normal(e, kn, meff)
        print(f"{name}: m_eff {meff:.6g} kg, w0 {w0:.6g} 1/s, beta {beta:.6g} 1/s, "
              f"gamman {gn:.6g} 1/s, t_c {tc:.6g} s")
    print(f"tangential u(t_c)/u0 on a wall: {tangential_ratio(e, kn, kt, d, rho):.6g}")
