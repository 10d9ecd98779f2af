// Fluid-particle drag laws as per-particle implicit coefficients.
//
// Plain C++17, no OpenFOAM, no LIGGGHTS. Every law returns K (N s/m) such that the drag
// on one particle is f_d = K (u - v), u the fluid velocity of its cell, v its own: the
// form both the explicit and the implicit (CFDEM "Ksl") coupling need.
//
// Sign and formulation: "model A" of SPEC section 3 (Zhou et al. 2010, set II): the gas
// feels -eps grad p and -sum f_d / V_c, the particle feels f_d and -V_p grad p.
#ifndef CFDDEM_DRAG_H
#define CFDDEM_DRAG_H

#include <cmath>

namespace cfddem {
namespace drag {

constexpr double pi = 3.14159265358979323846;

struct Fluid
{
    double density;    // kg/m^3
    double viscosity;  // dynamic, Pa s
};

// Particle Reynolds number of SPEC section 4: Re = rho_f d eps |u_r| / mu_f.
inline double reynolds(const Fluid& f, double diameter, double voidage, double slip)
{
    return f.density * diameter * voidage * slip / f.viscosity;
}

// Di Felice (1994), SPEC section 4:
//   f_d = (pi/8) C_d rho_f d^2 eps^2 |u_r| u_r eps^(-chi),
//   C_d = (0.63 + 4.8 Re^(-1/2))^2,  chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2).
// C_d |u_r| is computed as (0.63 sqrt|u_r| + 4.8 sqrt(mu / (rho d eps)))^2, which is the
// same product without the division by Re, so that K stays finite at zero slip.
inline double diFeliceCoefficient(const Fluid& f, double diameter, double voidage, double slip)
{
    const double re = reynolds(f, diameter, voidage, slip);
    // chi -> 3.7 as Re -> 0; the branch keeps log10(0) (a floating-point exception under
    // OpenFOAM's FOAM_SIGFPE) out of the zero-slip case.
    const double chi = re > 0.0 ? 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(re), 2)) : 3.7;
    const double root = 0.63 * std::sqrt(slip) + 4.8 * std::sqrt(f.viscosity / (f.density * diameter * voidage));
    const double cdTimesSlip = root * root;
    return pi / 8.0 * cdTimesSlip * f.density * diameter * diameter * std::pow(voidage, 2.0 - chi);
}

inline double sphereVolume(double diameter) { return pi / 6.0 * diameter * diameter * diameter; }

// Gidaspow (1994): Ergun for eps < 0.8, Wen-Yu above. K = beta V_p / (1 - eps), with the
// factor (1 - eps) of beta cancelled by hand, so that K stays finite for a lone particle
// (eps -> 1). In model A the dense branch gives Ergun's pressure drop exactly (SPEC V4).
inline double gidaspowCoefficient(const Fluid& f, double diameter, double voidage, double slip)
{
    const double volume = sphereVolume(diameter);
    if (voidage < 0.8)
        return (150.0 * (1.0 - voidage) * f.viscosity / (voidage * diameter * diameter)
                + 1.75 * f.density * slip / diameter) * volume;
    // Wen-Yu: beta = 3/4 C_d eps (1 - eps) rho |u_r| / d eps^-2.65, with Schiller-Naumann
    // C_d (0.44 above Re = 1000); C_d |u_r| taken through C_d Re to stay finite at zero slip.
    const double re = reynolds(f, diameter, voidage, slip);
    const double cdTimesRe = re >= 1000.0 ? 0.44 * re : 24.0 * (1.0 + 0.15 * std::pow(re, 0.687));
    const double cdTimesSlip = cdTimesRe * f.viscosity / (f.density * diameter * voidage);
    return 0.75 * cdTimesSlip * voidage * f.density / diameter * std::pow(voidage, -2.65) * volume;
}

// The same law as the interphase coefficient beta (kg/m^3/s) per unit volume of mixture.
inline double gidaspowBeta(const Fluid& f, double diameter, double voidage, double slip)
{
    return gidaspowCoefficient(f, diameter, voidage, slip) * (1.0 - voidage) / sphereVolume(diameter);
}

// Ergun (1952) pressure gradient (Pa/m) of a packed bed at superficial velocity U.
inline double ergunPressureGradient(const Fluid& f, double diameter, double voidage, double superficial)
{
    const double solids = 1.0 - voidage;
    const double e3 = voidage * voidage * voidage;
    return 150.0 * solids * solids * f.viscosity * superficial / (e3 * diameter * diameter)
         + 1.75 * solids * f.density * superficial * superficial / (e3 * diameter);
}

// Wen and Yu (1966) minimum fluidization velocity: Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7.
inline double wenYuMinimumFluidization(const Fluid& f, double diameter, double particleDensity, double g)
{
    const double ar = f.density * (particleDensity - f.density) * g * diameter * diameter * diameter
                    / (f.viscosity * f.viscosity);
    const double reMf = std::sqrt(33.7 * 33.7 + 0.0408 * ar) - 33.7;
    return reMf * f.viscosity / (f.density * diameter);
}

} // namespace drag
} // namespace cfddem

#endif
