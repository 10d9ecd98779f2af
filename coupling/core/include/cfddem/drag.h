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
    const double logRe = std::log10(re);  // -inf at zero slip: chi -> 3.7, as the limit
    const double chi = 3.7 - 0.65 * std::exp(-0.5 * (1.5 - logRe) * (1.5 - logRe));
    const double root = 0.63 * std::sqrt(slip) + 4.8 * std::sqrt(f.viscosity / (f.density * diameter * voidage));
    const double cdTimesSlip = root * root;
    return pi / 8.0 * cdTimesSlip * f.density * diameter * diameter * std::pow(voidage, 2.0 - chi);
}

// Schiller-Naumann drag coefficient, the dilute branch of Gidaspow (Wen and Yu 1966).
inline double schillerNaumannCd(double re)
{
    if (re >= 1000.0) return 0.44;
    if (re <= 0.0) return 0.0;  // used only as Cd * Re below; see gidaspowCoefficient
    return 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
}

// Gidaspow (1994): Ergun for eps < 0.8, Wen-Yu above. Interphase coefficient beta
// (kg/m^3/s) per unit volume of mixture, turned into K = beta V_p / (1 - eps).
// In model A the dense branch gives Ergun's pressure drop exactly (SPEC V4).
inline double gidaspowBeta(const Fluid& f, double diameter, double voidage, double slip)
{
    const double solids = 1.0 - voidage;
    if (voidage < 0.8)
        return 150.0 * solids * solids * f.viscosity / (voidage * diameter * diameter)
             + 1.75 * solids * f.density * slip / diameter;
    // Wen-Yu: 3/4 Cd eps (1-eps) rho |u_r| / d eps^-2.65, Cd |u_r| via Re to stay finite.
    const double re = reynolds(f, diameter, voidage, slip);
    const double cdTimesRe = re >= 1000.0 ? 0.44 * re : 24.0 * (1.0 + 0.15 * std::pow(re, 0.687));
    const double cdTimesSlip = cdTimesRe * f.viscosity / (f.density * diameter * voidage);
    return 0.75 * cdTimesSlip * voidage * solids * f.density / diameter * std::pow(voidage, -2.65);
}

inline double sphereVolume(double diameter) { return pi / 6.0 * diameter * diameter * diameter; }

inline double gidaspowCoefficient(const Fluid& f, double diameter, double voidage, double slip)
{
    return gidaspowBeta(f, diameter, voidage, slip) * sphereVolume(diameter) / (1.0 - voidage);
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
