// van der Waals (Hamaker) cohesion between spheres and between a sphere and a wall.
//
// Plain C++ (C++11, as LIGGGHTS is compiled so), header-only: the LIGGGHTS cohesion model (liggghts-plugins/) and the unit
// tests include this same file, so the DEM and the tests cannot disagree on the formula.
//
// SPEC section 2 / paper Table 1:
//   particle-particle  F = H R* / (6 h^2),  R* = Ri Rj / (Ri + Rj)
//   particle-wall      F = H R  / (6 h^2)   (a wall is a sphere of infinite radius: R* -> R)
//   h floored at h_min; zero beyond the cut-off h_cut.
// The default cut-off is where F has fallen to a fraction f of the lighter body's weight W:
//   H R* / (6 h_cut^2) = f W  =>  h_cut = sqrt(H R* / (6 f W)).
#ifndef CFDDEM_VAN_DER_WAALS_H
#define CFDDEM_VAN_DER_WAALS_H

#include <algorithm>
#include <cmath>

namespace cfddem {
namespace vdw {

// Defaults of the paper (section 2.2) and of SPEC section 2.
constexpr double defaultMinSeparation = 4.0e-10;       // m
constexpr double defaultCutoffWeightFraction = 0.05;   // of the lighter particle's weight

// R* of two spheres; a wall is the limit Rj -> infinity, i.e. R* = Ri.
inline double effectiveRadius(double radiusI, double radiusJ)
{
    return radiusI * radiusJ / (radiusI + radiusJ);
}

// The law for one pair of materials (one Hamaker constant), with the constants every
// evaluation needs computed once: the DEM evaluates it for every close pair at every step.
class HamakerLaw
{
public:
    HamakerLaw() = default;
    HamakerLaw(double hamaker, double minSeparation)
        : hamaker_(hamaker),
          minSeparation_(minSeparation),
          hamakerOverSix_(hamaker / 6.0),
          floorForcePerRadius_(hamaker / (6.0 * minSeparation * minSeparation))
    {}

    double hamaker() const { return hamaker_; }
    double minSeparation() const { return minSeparation_; }
    bool active() const { return hamaker_ > 0.0; }

    // Magnitude (N, attractive) at surface gap `gap` (m). Overlap (gap <= 0) and gaps
    // below the floor use the floor: the force is capped there.
    double force(double effRadius, double gap) const
    {
        if (gap <= minSeparation_) return floorForcePerRadius_ * effRadius;
        return hamakerOverSix_ * effRadius / (gap * gap);
    }

    // Largest force the law gives: its value at the floor (F_max of SPEC section 2).
    double maxForce(double effRadius) const { return floorForcePerRadius_ * effRadius; }

    // Whether force(effRadius, gap) >= threshold, without a division: the DEM asks this
    // of every close pair, and most of them lie beyond the cut-off.
    bool reaches(double effRadius, double gap, double threshold) const
    {
        if (gap <= minSeparation_) return floorForcePerRadius_ * effRadius >= threshold;
        return hamakerOverSix_ * effRadius >= threshold * gap * gap;
    }

private:
    double hamaker_ = 0.0;
    double minSeparation_ = defaultMinSeparation;
    double hamakerOverSix_ = 0.0;
    double floorForcePerRadius_ = 0.0;
};

// The same law in one call, for checks and tables.
inline double forceMagnitude(double hamaker, double effRadius, double gap, double minSeparation)
{
    return HamakerLaw(hamaker, minSeparation).force(effRadius, gap);
}

inline double maxForce(double hamaker, double effRadius, double minSeparation)
{
    return HamakerLaw(hamaker, minSeparation).maxForce(effRadius);
}

// Gap at which the force equals `fraction` * `weight` (m). Zero when H = 0.
inline double cutoffFromWeight(double hamaker, double effRadius, double weight, double fraction)
{
    return std::sqrt(hamaker * effRadius / (6.0 * fraction * weight));
}

// The weight criterion stated on the force: the law is kept while F >= fraction * weight,
// which for gaps above the floor is exactly gap <= cutoffFromWeight(...). Used by the DEM
// model because it needs no square root per pair.
inline bool withinWeightCutoff(double force, double weight, double fraction)
{
    return force >= fraction * weight;
}

// Weight of a sphere of the given radius and density (N).
inline double sphereWeight(double radius, double density, double gravity)
{
    constexpr double pi = 3.14159265358979323846;
    return 4.0 / 3.0 * pi * radius * radius * radius * density * gravity;
}

} // namespace vdw
} // namespace cfddem

#endif
