// Reference of SPEC V6 from coupling/core: the Di Felice terminal speed (voidage 1) and the
// settling speed history of the single-particle ODE (model A: the particle's net weight
// (rho_p - rho_f) V g against the drag), printed for tests/validation/settling.py.
//   settlingReference <d> <rho_p> <rho_f> <mu_f> <g> <dt> <steps>
// Output: "terminal <w>" then one "t w" line per step.
#include "cfddem/drag.h"
#include "cfddem/singleParticle.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv)
{
    if (argc != 8)
    {
        std::fprintf(stderr, "usage: settlingReference d rho_p rho_f mu_f g dt steps\n");
        return 2;
    }
    const cfddem::settling::Sphere sphere{std::atof(argv[1]), std::atof(argv[2])};
    const cfddem::drag::Fluid air{std::atof(argv[3]), std::atof(argv[4])};
    const double g = std::atof(argv[5]), dt = std::atof(argv[6]);
    const int steps = std::atoi(argv[7]);
    const auto K = [&](double slip) { return cfddem::drag::diFeliceCoefficient(air, sphere.diameter, 1.0, slip); };
    std::printf("terminal %.12g\n", cfddem::settling::terminalSpeed(sphere, air, g, K));
    const auto w = cfddem::settling::speedHistory(sphere, air, g, K, dt, steps);
    for (int n = 0; n <= steps; n++) std::printf("%.10g %.12g\n", n * dt, w[n]);
    return 0;
}
