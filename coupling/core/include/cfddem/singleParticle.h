// One sphere settling from rest in still fluid (voidage 1), the reference of SPEC V6.
//
// Model A (SPEC section 3): the particle feels gravity, the pressure-gradient force of the
// hydrostatic gas, -V_p grad p = rho_f V_p g (up), and the drag K(|v|) (0 - v):
//   m dv/dt = -(rho_p - rho_f) V_p g - K(|v|) v          (v > 0 upward)
#ifndef CFDDEM_SINGLE_PARTICLE_H
#define CFDDEM_SINGLE_PARTICLE_H

#include "cfddem/drag.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

namespace cfddem {
namespace settling {

// K(slip) for the single particle at voidage 1, e.g. Di Felice.
using DragCoefficient = std::function<double(double slip)>;

struct Sphere
{
    double diameter;
    double density;
};

// Terminal settling speed (m/s, > 0): (rho_p - rho_f) V g = K(w) w, by bisection
// (the drag K(w) w grows monotonically with w for every law here).
inline double terminalSpeed(const Sphere& s, const drag::Fluid& f, double g, const DragCoefficient& K)
{
    const double netWeight = (s.density - f.density) * drag::sphereVolume(s.diameter) * g;
    if (netWeight <= 0.0) throw std::invalid_argument("terminalSpeed: the particle does not sink");
    double lo = 0.0, hi = 1.0;
    while (K(hi) * hi < netWeight) hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; i++)
    {
        const double mid = 0.5 * (lo + hi);
        (K(mid) * mid < netWeight ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Settling speed w(t) = -v(t) at t = 0, dt, ..., steps*dt, by classical Runge-Kutta 4.
inline std::vector<double> speedHistory(const Sphere& s, const drag::Fluid& f, double g,
                                        const DragCoefficient& K, double dt, int steps)
{
    const double volume = drag::sphereVolume(s.diameter);
    const double mass = s.density * volume;
    const double netWeight = (s.density - f.density) * volume * g;
    auto accel = [&](double w) { return (netWeight - K(w) * w) / mass; };
    std::vector<double> w(steps + 1, 0.0);
    for (int n = 0; n < steps; n++)
    {
        const double k1 = accel(w[n]);
        const double k2 = accel(w[n] + 0.5 * dt * k1);
        const double k3 = accel(w[n] + 0.5 * dt * k2);
        const double k4 = accel(w[n] + dt * k3);
        w[n + 1] = w[n] + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return w;
}

} // namespace settling
} // namespace cfddem

#endif
