// References of the SPEC section 7 validations, from the same coupling/core formulas that
// the unit tests check, printed for the scripts in tests/validation:
//   reference settling <d> <rho_p> <rho_f> <mu_f> <g> <dt> <steps>
//       V6: "terminal <w>", then one "t w" line per step of the single-particle ODE
//       (model A: net weight (rho_p - rho_f) V g against the Di Felice drag at eps = 1)
//   reference ergun <d> <rho_f> <mu_f> <eps> <U>
//       V4: the Ergun pressure gradient (Pa/m) at voidage eps and superficial velocity U
#include "cfddem/drag.h"
#include "cfddem/singleParticle.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

int usage()
{
    std::fprintf(stderr, "usage: reference settling d rho_p rho_f mu_f g dt steps\n"
                         "       reference ergun d rho_f mu_f eps U\n");
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc == 9 && std::strcmp(argv[1], "settling") == 0)
    {
        const cfddem::settling::Sphere sphere{std::atof(argv[2]), std::atof(argv[3])};
        const cfddem::drag::Fluid air{std::atof(argv[4]), std::atof(argv[5])};
        const double g = std::atof(argv[6]), dt = std::atof(argv[7]);
        const int steps = std::atoi(argv[8]);
        const auto K = [&](double slip) { return cfddem::drag::diFeliceCoefficient(air, sphere.diameter, 1.0, slip); };
        std::printf("terminal %.12g\n", cfddem::settling::terminalSpeed(sphere, air, g, K));
        const auto w = cfddem::settling::speedHistory(sphere, air, g, K, dt, steps);
        for (int n = 0; n <= steps; n++) std::printf("%.10g %.12g\n", n * dt, w[n]);
        return 0;
    }
    if (argc == 7 && std::strcmp(argv[1], "ergun") == 0)
    {
        const cfddem::drag::Fluid air{std::atof(argv[3]), std::atof(argv[4])};
        std::printf("%.12g\n", cfddem::drag::ergunPressureGradient(air, std::atof(argv[2]), std::atof(argv[5]),
                                                                   std::atof(argv[6])));
        return 0;
    }
    return usage();
}
