// Points that share a sphere's volume equally, for the "divided" voidage of SPEC Eq. 6:
// alpha_i (the fraction of particle i inside a cell) is the fraction of its points that
// lie in the cell. Built once per run for the unit sphere; scaled by each radius.
//
// Construction: nShells shells of equal volume (radii at the shells' volume midpoints,
// r_k = ((k + 1/2) / nShells)^(1/3)), each with nDirections points on a Fibonacci
// spiral, successive shells rotated so that no two share a direction.
#ifndef CFDDEM_SPHERE_QUADRATURE_H
#define CFDDEM_SPHERE_QUADRATURE_H

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace cfddem {

class SphereQuadrature
{
public:
    SphereQuadrature(int nShells, int nDirections)
    {
        if (nShells < 1 || nDirections < 1)
            throw std::invalid_argument("SphereQuadrature: nShells and nDirections must be >= 1");
        const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
        points_.reserve(static_cast<size_t>(nShells) * nDirections);
        for (int k = 0; k < nShells; k++)
        {
            const double r = std::cbrt((k + 0.5) / nShells);
            const double twist = 2.39996322972865332 * k / nShells;  // rotate shell k about z
            for (int j = 0; j < nDirections; j++)
            {
                const double z = 1.0 - (2.0 * j + 1.0) / nDirections;
                const double rho = std::sqrt(1.0 - z * z);
                const double phi = golden * j + twist;
                points_.push_back({r * rho * std::cos(phi), r * rho * std::sin(phi), r * z});
            }
        }
    }

    // Offsets from the centre of a unit sphere; each point stands for 1/size() of it.
    const std::vector<std::array<double, 3>>& unitPoints() const { return points_; }
    size_t size() const { return points_.size(); }
    double weight() const { return 1.0 / static_cast<double>(points_.size()); }

private:
    std::vector<std::array<double, 3>> points_;
};

// Exact fraction of a sphere's volume beyond a plane at signed distance a from its centre
// (a in units of the radius, -1..1): the cap volume pi (1-a)^2 (2+a) / 3 over 4 pi / 3.
inline double sphereCapFraction(double a)
{
    if (a >= 1.0) return 0.0;
    if (a <= -1.0) return 1.0;
    return (1.0 - a) * (1.0 - a) * (2.0 + a) / 4.0;
}

} // namespace cfddem

#endif
