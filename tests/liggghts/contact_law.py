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

Capture of two equal beads by van der Waals cohesion (SPEC section 2: F = H R* / (6 h^2), h
floored at h_min, zero beyond h_cut; R* = d/4). Outside contact the force is conservative:
crossing the well from h_cut to contact gives the relative motion (m_eff = m/2) the work
    W = F_max h_min + (H R* / 6) (1/h_min - 1/h_cut),  F_max = H R* / (6 h_min^2),
so a relative approach speed v arrives at contact with v_c^2 = v^2 + 2 W / m_eff. In contact
the pull is F_max: with y = delta - F_max/k_n the motion is the damped oscillator above,
y(0) = -F_max/k_n, y'(0) = v_c, and the contact ends where y returns to -F_max/k_n. The
beads escape if the speed u they leave contact with climbs out of the well, u^2 > 2 W / m_eff;
the capture speed is the v at which u^2 = 2 W / m_eff (bisection: u rises with v).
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


def _contact_exit_speed(vc, a, w0, beta):
    """The speed with which y'' + 2 beta y' + w0^2 y = 0, y(0) = -a, y'(0) = vc > 0, first
    returns to y = -a moving down (0 if it never does: the contact holds)."""
    wd = math.sqrt(w0 * w0 - beta * beta)
    A, B = -a, (vc - beta * a) / wd

    def y(t):
        return math.exp(-beta * t) * (A * math.cos(wd * t) + B * math.sin(wd * t))

    def dy(t):
        c, s_ = math.cos(wd * t), math.sin(wd * t)
        return math.exp(-beta * t) * ((B * wd - beta * A) * c - (A * wd + beta * B) * s_)

    period = 2.0 * math.pi / wd
    steps = 4000
    previous = 0.0
    for k in range(1, 2 * steps + 1):  # the first period is enough: the amplitude decays
        t = k * period / steps
        if y(t) + a <= 0.0 and y(previous) + a > 0.0:
            lo, hi = previous, t
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if y(mid) + a > 0.0:
                    lo = mid
                else:
                    hi = mid
            return -dy(hi)
        previous = t
    return 0.0


def capture_speed(e, kn, d, rho, H, hmin, hcut, kreal=0.0):
    """The relative approach speed (m/s) below which two equal beads stick (see above):
    restitution e and stiffness kn of the pair's linear spring-dashpot, Hamaker constant H,
    floor hmin and cut-off gap hcut of the van der Waals force. kreal > 0: stiffness-
    consistent cohesion (SPEC section 2, Kobayashi et al. 2013), the force scaled by
    sqrt(kn / kreal), so that F_max^2 / (2 kn) is the energy a contact of stiffness kreal
    stores."""
    if kreal > 0.0:
        H = H * math.sqrt(kn / kreal)
    m_eff = bead_mass(d, rho) / 2.0
    w0, beta, _, _ = normal(e, kn, m_eff)
    r_star = d / 4.0
    f_max = H * r_star / (6.0 * hmin * hmin)
    well = f_max * hmin + H * r_star / 6.0 * (1.0 / hmin - 1.0 / hcut)
    a = f_max / kn

    def escapes(v):
        vc = math.sqrt(v * v + 2.0 * well / m_eff)
        return _contact_exit_speed(vc, a, w0, beta) ** 2 > 2.0 * well / m_eff

    lo, hi = 0.0, 1.0
    if escapes(lo) or not escapes(hi):
        raise ValueError("capture_speed: no capture speed between 0 and 1 m/s")
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if escapes(mid):
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def hertz_impact_stiffness(E, nu, d, rho, v):
    """The linear spring k (N/m) that reaches the maximum overlap of a Hertzian impact of two
    equal spheres (Young's modulus E, Poisson ratio nu) at relative speed v:
    delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), E* = E / (2 (1 - nu^2)), R* = d/4,
    m* = m/2, and m* v^2 = k delta_max^2."""
    e_star = E / (2.0 * (1.0 - nu * nu))
    m_star = bead_mass(d, rho) / 2.0
    delta = (15.0 * m_star * v * v / (16.0 * e_star * math.sqrt(d / 4.0))) ** 0.4
    return m_star * v * v / delta ** 2


def hertz_energy_stiffness(E, nu, d, F):
    """The linear spring k (N/m) that stores the elastic energy of a Hertzian contact of two
    equal spheres held by the force F: U = (2/5) F delta, delta = (3 F / (4 E* sqrt(R*)))^(2/3),
    and F^2 / (2 k) = U."""
    e_star = E / (2.0 * (1.0 - nu * nu))
    delta = (3.0 * F / (4.0 * e_star * math.sqrt(d / 4.0))) ** (2.0 / 3.0)
    return 5.0 * F / (4.0 * delta)


def readings_table():
    """The numbers of docs/contact-readings.md: the capture speeds of two beads under each
    reading, and the Hertzian stiffness of the paper's beads that k_real stands for."""
    d, rho, e, hmin, g = 580e-6, 1556.0, 0.9, 4e-10, 9.81
    weight = bead_mass(d, rho) * g
    print("| H (J) | Bo | h_cut (nm) | capture speed (mm/s): k_n 1000 | k_n 4000 | k_real 2e4 | k_n 4000, k_real 2e4 |")
    print("|---|---|---|---|---|---|---|")
    for H in (2.68e-19, 3.6e-19, 5.46e-19, 7.21e-19, 9.7e-19):
        r_star = d / 4.0
        hcut = math.sqrt(H * r_star / (6.0 * 0.05 * weight))   # SPEC section 2's cut-off
        speeds = [capture_speed(e, kn, d, rho, H, hmin, hcut, kreal)
                  for kn, kreal in ((1000.0, 0.0), (4000.0, 0.0), (1000.0, 2e4), (4000.0, 2e4))]
        bo = H * r_star / (6.0 * hmin * hmin) / weight
        print(f"| {H:.3g} | {bo:.1f} | {hcut * 1e9:.2f} | " + " | ".join(f"{1e3 * v:.2f}" for v in speeds) + " |")
    f_max = 3.6e-19 * (d / 4.0) / (6.0 * hmin * hmin)
    print()
    print("| E (GPa), nu 0.3 | k of an impact at 0.05 / 0.1 / 0.5 m/s (N/m) | k storing the energy at CSB30's F_max (N/m) |")
    print("|---|---|---|")
    for E in (5e9, 10e9, 30e9):
        impacts = " / ".join(f"{hertz_impact_stiffness(E, 0.3, d, rho, v):.3g}" for v in (0.05, 0.1, 0.5))
        print(f"| {E / 1e9:g} | {impacts} | {hertz_energy_stiffness(E, 0.3, d, f_max):.3g} |")


if __name__ == "__main__":
    d, rho, kn, kt, e = 580e-6, 1556.0, 1000.0, 285.7, 0.9
    m = bead_mass(d, rho)
    for name, meff in (("bead-bead", m / 2), ("bead-wall", m)):
        w0, beta, gn, tc = normal(e, kn, meff)
        print(f"{name}: m_eff {meff:.6g} kg, w0 {w0:.6g} 1/s, beta {beta:.6g} 1/s, "
              f"gamman {gn:.6g} 1/s, t_c {tc:.6g} s")
    print(f"tangential u(t_c)/u0 on a wall: {tangential_ratio(e, kn, kt, d, rho):.6g}")
    print()
    readings_table()
