// Unit tests of the drag laws, the Ergun and Wen-Yu references, the single-particle
// settling reference (V6) and the sphere quadrature of the divided voidage.
#include "cfddem/drag.h"
#include "cfddem/singleParticle.h"
#include "cfddem/sphereQuadrature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cmath>

namespace drag = cfddem::drag;

namespace {
const drag::Fluid air{1.2, 1.85e-5};  // SPEC section 3
constexpr double d = 580e-6, rhoP = 1556.0, g = 9.81;
} // namespace

TEST(DiFelice, MatchesTheWrittenFormulaAtModerateReynolds)
{
    const double eps = 0.6, slip = 0.5;
    const double re = air.density * d * eps * slip / air.viscosity;
    const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
    const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2) / 2);
    const double force = drag::pi / 8 * cd * air.density * d * d * eps * eps * slip * slip * std::pow(eps, -chi);
    EXPECT_NEAR(drag::diFeliceCoefficient(air, d, eps, slip) * slip, force, 1e-12 * force);
}

TEST(DiFelice, FiniteAtZeroSlipAndContinuousThere)
{
    const double k0 = drag::diFeliceCoefficient(air, d, 0.5, 0.0);
    const double kSmall = drag::diFeliceCoefficient(air, d, 0.5, 1e-12);
    EXPECT_TRUE(std::isfinite(k0));
    EXPECT_GT(k0, 0.0);
    EXPECT_NEAR(kSmall, k0, 1e-4 * k0);
}

TEST(DiFelice, ZeroSlipRaisesNoFloatingPointException)
{
    // Regression: log10(0) raised FE_DIVBYZERO, which OpenFOAM's FOAM_SIGFPE turns into a crash.
    std::feclearexcept(FE_ALL_EXCEPT);
    const double k = drag::diFeliceCoefficient(air, d, 0.4, 0.0);
    EXPECT_FALSE(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW)) << k;
}

TEST(Gidaspow, FiniteForALoneParticleAndAtZeroSlip)
{
    // Regression: K = beta V / (1 - eps) divided 0 by 0 at eps = 1.
    std::feclearexcept(FE_ALL_EXCEPT);
    const double lone = drag::gidaspowCoefficient(air, d, 1.0, 1.0);
    const double still = drag::gidaspowCoefficient(air, d, 0.9, 0.0);
    EXPECT_FALSE(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW));
    EXPECT_GT(lone, 0.0);
    EXPECT_GT(still, 0.0);
    // and continuous on the way there
    EXPECT_NEAR(drag::gidaspowCoefficient(air, d, 1.0 - 1e-9, 1.0), lone, 1e-6 * lone);
}

TEST(DiFelice, SingleSphereIsTheDallavalleDrag)
{
    // eps = 1: f = C_d rho (pi d^2 / 4) u^2 / 2 with C_d = (0.63 + 4.8/sqrt(Re))^2
    const double u = 2.0, re = air.density * d * u / air.viscosity;
    const double f = std::pow(0.63 + 4.8 / std::sqrt(re), 2) * air.density * drag::pi * d * d / 8 * u * u;
    EXPECT_NEAR(drag::diFeliceCoefficient(air, d, 1.0, u) * u, f, 1e-12 * f);
}

TEST(Gidaspow, DenseBranchReproducesErgunInModelA)
{
    // Gas at rest between fixed particles: eps grad p = n f_d, n = (1 - eps) / V_p, and
    // interstitial velocity u = U / eps.
    for (double eps : {0.36, 0.4, 0.45})
        for (double U : {0.05, 0.1, 0.15})
        {
            const double u = U / eps;
            const double n = (1 - eps) / drag::sphereVolume(d);
            const double gradP = n * drag::gidaspowCoefficient(air, d, eps, u) * u / eps;
            // Ergun (1952), written here: 150 mu (1-eps)^2 U/(eps^3 d^2) + 1.75 rho (1-eps) U^2/(eps^3 d)
            const double ergun = 150 * air.viscosity * std::pow(1 - eps, 2) * U / (std::pow(eps, 3) * d * d)
                               + 1.75 * air.density * (1 - eps) * U * U / (std::pow(eps, 3) * d);
            EXPECT_NEAR(gradP, ergun, 1e-12 * ergun) << "eps " << eps << " U " << U;
            EXPECT_NEAR(drag::ergunPressureGradient(air, d, eps, U), ergun, 1e-12 * ergun);
        }
}

TEST(Gidaspow, DiluteBranchIsWenYu)
{
    const double eps = 0.9, u = 1.0;
    const double re = eps * air.density * d * u / air.viscosity;
    const double cd = 24 / re * (1 + 0.15 * std::pow(re, 0.687));
    const double beta = 0.75 * cd * eps * (1 - eps) * air.density * u / d * std::pow(eps, -2.65);
    EXPECT_NEAR(drag::gidaspowBeta(air, d, eps, u), beta, 1e-12 * beta);
}

TEST(DragLaws, DiFeliceAndErgunDifferByAtMostAboutTwentyPercentInPackedBeds)
{
    // SPEC V4: the two laws differ by up to about 20 % between eps = 0.36 and 0.45 at low Re.
    for (double eps : {0.36, 0.40, 0.45})
    {
        const double u = 0.1 / eps;
        const double kDf = drag::diFeliceCoefficient(air, d, eps, u);
        const double kGi = drag::gidaspowCoefficient(air, d, eps, u);
        EXPECT_LT(std::fabs(kDf / kGi - 1.0), 0.20) << "eps " << eps;
    }
}

TEST(WenYu, MinimumFluidizationOfThePapersBeadsIs0155)
{
    // SPEC V5: Wen-Yu gives 0.155 m/s for the sugar beads in air.
    EXPECT_NEAR(drag::wenYuMinimumFluidization(air, d, rhoP, g), 0.155, 0.003);
}

TEST(Settling, TerminalSpeedBalancesNetWeightAndDrag)
{
    const cfddem::settling::Sphere bead{d, rhoP};
    auto K = [](double w) { return drag::diFeliceCoefficient(air, d, 1.0, w); };
    const double wt = cfddem::settling::terminalSpeed(bead, air, g, K);
    const double netWeight = (rhoP - air.density) * drag::sphereVolume(d) * g;
    EXPECT_NEAR(K(wt) * wt, netWeight, 1e-9 * netWeight);
    EXPECT_GT(wt, 1.0);
    EXPECT_LT(wt, 10.0);
}

TEST(Settling, HistoryStartsAtRestAcceleratesAtReducedGravityAndReachesTerminal)
{
    const cfddem::settling::Sphere bead{d, rhoP};
    auto K = [](double w) { return drag::diFeliceCoefficient(air, d, 1.0, w); };
    const double dt = 1e-4;
    const auto w = cfddem::settling::speedHistory(bead, air, g, K, dt, 30000);
    EXPECT_EQ(w.front(), 0.0);
    // first step: drag still small, acceleration (1 - rho_f/rho_p) g
    EXPECT_NEAR(w[1] / dt, (1 - air.density / rhoP) * g, 0.02 * g);
    for (size_t n = 1; n < w.size(); n++) ASSERT_GE(w[n], w[n - 1]);
    const double wt = cfddem::settling::terminalSpeed(bead, air, g, K);
    EXPECT_NEAR(w.back(), wt, 1e-6 * wt);
}

TEST(SphereQuadrature, PointsLieInsideAndBalance)
{
    const cfddem::SphereQuadrature q(6, 48);
    ASSERT_EQ(q.size(), 288u);
    double c[3] = {0, 0, 0}, r2 = 0;
    for (const auto& p : q.unitPoints())
    {
        const double rr = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
        EXPECT_LT(rr, 1.0);
        r2 += rr * q.weight();
        for (int k = 0; k < 3; k++) c[k] += p[k] * q.weight();
    }
    for (int k = 0; k < 3; k++) EXPECT_NEAR(c[k], 0.0, 0.01);
    EXPECT_NEAR(r2, 3.0 / 5.0, 0.01);  // <r^2> of a uniform unit ball
}

// The exact share of a unit ball beyond a plane at distance a (in radii) from its centre:
// the slices' volume, the integral of pi (1 - x^2) from a to 1, over the ball's 4 pi / 3;
// all of it beyond a plane behind the ball, none beyond one ahead of it.
namespace {
double ballShareBeyond(double a)
{
    const double c = std::clamp(a, -1.0, 1.0);
    return 0.75 * ((1 - c) - (1 - c * c * c) / 3);
}
} // namespace

TEST(SphereQuadrature, FractionBeyondAPlaneMatchesTheSphericalCap)
{
    // A cell face cutting the particle: the divided voidage must share its volume right.
    // Against ballShareBeyond, over planes every 0.05 radius across each axis: the worst and
    // the mean error, for the cases' quadrature (the divided model's default 4 x 16, 64
    // points) and a finer one (6 x 48). Shells at radii linear in k instead of their volume
    // midpoints give 0.13 and 0.06-0.064.
    struct Bound { int shells, directions; double worst, mean; };
    for (const Bound b : {Bound{4, 16, 0.055, 0.0125}, Bound{6, 48, 0.025, 0.006}})
    {
        const cfddem::SphereQuadrature q(b.shells, b.directions);
        double worst = 0, sum = 0;
        int planes = 0;
        for (int k = -19; k <= 19; k++)
            for (int axis = 0; axis < 3; axis++)
            {
                const double a = 0.05 * k;
                double beyond = 0;
                for (const auto& p : q.unitPoints()) beyond += (p[axis] > a) ? q.weight() : 0.0;
                const double error = std::fabs(beyond - ballShareBeyond(a));
                worst = std::max(worst, error);
                sum += error;
                planes++;
            }
        EXPECT_LE(worst, b.worst) << b.shells << " x " << b.directions;
        EXPECT_LE(sum / planes, b.mean) << b.shells << " x " << b.directions;
    }
}

TEST(SphereQuadrature, CapFractionIsTheCapVolume)
{
    // the exact share the divided voidage takes where one face plane cuts a particle
    for (double a : {-1.5, -1.0, -0.6, 0.0, 0.3, 0.9, 1.0, 2.0})
        EXPECT_NEAR(cfddem::sphereCapFraction(a), ballShareBeyond(a), 1e-15) << "a " << a;
}

TEST(SphereQuadrature, RejectsEmptyConstruction)
{
    EXPECT_THROW(cfddem::SphereQuadrature(0, 10), std::invalid_argument);
}
