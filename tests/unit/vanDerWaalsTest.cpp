// Unit tests of the van der Waals law (coupling/core/include/cfddem/vanDerWaals.h):
// formula, floor, cut-off and SPEC section 2's reference table (validation V1).
#include "cfddem/vanDerWaals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

namespace vdw = cfddem::vdw;

namespace {

// The paper's sugar beads (SPEC section 2).
constexpr double diameter = 580e-6;
constexpr double radius = 0.5 * diameter;
constexpr double density = 1556.0;
constexpr double g = 9.81;
constexpr double hMin = 4e-10;

double beadWeight() { return vdw::sphereWeight(radius, density, g); }

// Relative difference, for the 0.5 % of V1.
double relErr(double measured, double reference) { return std::fabs(measured - reference) / std::fabs(reference); }

} // namespace

TEST(VanDerWaals, EffectiveRadiusOfEqualSpheresIsHalfTheRadius)
{
    EXPECT_DOUBLE_EQ(vdw::effectiveRadius(radius, radius), 0.5 * radius);
    EXPECT_DOUBLE_EQ(vdw::effectiveRadius(1.0, 3.0), 0.75);
}

TEST(VanDerWaals, PairForceIsHamakerDiameterOver24GapSquared)
{
    // Paper's form for equal spheres: H d / (24 h^2).
    const double H = 3.6e-19;
    for (double h : {1e-9, 5e-9, 2e-8})
    {
        const double F = vdw::forceMagnitude(H, vdw::effectiveRadius(radius, radius), h, hMin);
        EXPECT_NEAR(F, H * diameter / (24.0 * h * h), 1e-12 * F);
    }
}

TEST(VanDerWaals, WallForceIsTwiceThePairForceAtTheSameGap)
{
    const double H = 9.7e-19, h = 3e-9;
    const double pair = vdw::forceMagnitude(H, vdw::effectiveRadius(radius, radius), h, hMin);
    const double wall = vdw::forceMagnitude(H, radius, h, hMin);
    EXPECT_NEAR(wall, 2.0 * pair, 1e-12 * wall);
    EXPECT_NEAR(wall, H * diameter / (12.0 * h * h), 1e-12 * wall);
}

TEST(VanDerWaals, FloorCapsTheForceInContactAndBelowMinimumSeparation)
{
    const double H = 2.68e-19, Rs = vdw::effectiveRadius(radius, radius);
    const double atFloor = vdw::forceMagnitude(H, Rs, hMin, hMin);
    EXPECT_DOUBLE_EQ(vdw::forceMagnitude(H, Rs, 0.1 * hMin, hMin), atFloor);
    EXPECT_DOUBLE_EQ(vdw::forceMagnitude(H, Rs, 0.0, hMin), atFloor);
    EXPECT_DOUBLE_EQ(vdw::forceMagnitude(H, Rs, -1e-6, hMin), atFloor);  // overlap
    EXPECT_DOUBLE_EQ(vdw::maxForce(H, Rs, hMin), atFloor);
    EXPECT_LT(vdw::forceMagnitude(H, Rs, 1.01 * hMin, hMin), atFloor);
}

TEST(VanDerWaals, ZeroHamakerGivesZeroForceAndCutoff)
{
    EXPECT_EQ(vdw::forceMagnitude(0.0, radius, 1e-9, hMin), 0.0);
    EXPECT_EQ(vdw::cutoffFromWeight(0.0, radius, beadWeight(), 0.05), 0.0);
}

TEST(VanDerWaals, WeightCriterionKeepsTheForceExactlyUpToTheCutoffGap)
{
    const double H = 3.6e-19, Rs = vdw::effectiveRadius(radius, radius), W = beadWeight();
    const double hCut = vdw::cutoffFromWeight(H, Rs, W, 0.05);
    EXPECT_NEAR(vdw::forceMagnitude(H, Rs, hCut, hMin), 0.05 * W, 1e-12 * W);
    const double inside = vdw::forceMagnitude(H, Rs, hCut * (1.0 - 1e-9), hMin);
    const double beyond = vdw::forceMagnitude(H, Rs, hCut * (1.0 + 1e-9), hMin);
    EXPECT_TRUE(vdw::withinWeightCutoff(inside, W, 0.05));
    EXPECT_FALSE(vdw::withinWeightCutoff(beyond, W, 0.05));
}

TEST(VanDerWaals, ReachesAgreesWithTheForceAcrossTheFloorAndTheCutoff)
{
    const vdw::HamakerLaw law(3.6e-19, hMin);
    const double Rs = vdw::effectiveRadius(radius, radius), W = beadWeight();
    const double hCut = vdw::cutoffFromWeight(law.hamaker(), Rs, W, 0.05);
    for (double gap : {-1e-6, 0.0, 0.5 * hMin, hMin, 2e-9, hCut * (1 - 1e-9), hCut * (1 + 1e-9), 1e-6})
    {
        EXPECT_EQ(law.reaches(Rs, gap, 0.05 * W), law.force(Rs, gap) >= 0.05 * W) << "gap " << gap;
    }
    EXPECT_TRUE(law.reaches(Rs, hCut * (1 - 1e-9), 0.05 * W));
    EXPECT_FALSE(law.reaches(Rs, hCut * (1 + 1e-9), 0.05 * W));
    // a threshold above F_max is never reached, not even in contact
    EXPECT_FALSE(law.reaches(Rs, -1e-6, 1.0001 * law.maxForce(Rs)));
}

TEST(VanDerWaals, InactiveLawForZeroHamaker)
{
    EXPECT_FALSE(vdw::HamakerLaw(0.0, hMin).active());
    EXPECT_FALSE(vdw::HamakerLaw().active());
    EXPECT_TRUE(vdw::HamakerLaw(1e-21, hMin).active());
}

TEST(VanDerWaals, SphereWeightOfThePapersBead)
{
    // SPEC section 2: m g = 1.5594e-6 N.
    EXPECT_LT(relErr(beadWeight(), 1.5594e-6), 1e-4);
}

// V1: SPEC section 2's table, to 0.5 %.
struct TableRow
{
    const char* name;
    double hamaker;    // J
    double fMaxPair;   // N
    double bond;       // F_max / (m g), paper Table 3 (unrounded)
    double hCutPairNm; // nm
};

void PrintTo(const TableRow& row, std::ostream* os) { *os << row.name; }

class SpecTable : public ::testing::TestWithParam<TableRow> {};

TEST_P(SpecTable, MaximumForceBondNumberAndCutoffMatchToHalfAPercent)
{
    const TableRow row = GetParam();
    const double Rs = vdw::effectiveRadius(radius, radius);
    const double fMax = vdw::maxForce(row.hamaker, Rs, hMin);
    const double bond = fMax / beadWeight();
    const double hCut = vdw::cutoffFromWeight(row.hamaker, Rs, beadWeight(), vdw::defaultCutoffWeightFraction);
    EXPECT_LT(relErr(fMax, row.fMaxPair), 0.005) << row.name << " F_max " << fMax;
    EXPECT_LT(relErr(bond, row.bond), 0.005) << row.name << " Bo " << bond;
    EXPECT_LT(relErr(hCut * 1e9, row.hCutPairNm), 0.005) << row.name << " h_cut " << hCut;
}

INSTANTIATE_TEST_SUITE_P(
    Paper, SpecTable,
    ::testing::Values(TableRow{"CSB20", 2.68e-19, 4.048e-5, 25.96, 9.11},
                      TableRow{"CSB30", 3.6e-19, 5.437e-5, 34.87, 10.56},
                      TableRow{"CSB35", 5.46e-19, 8.247e-5, 52.88, 13.01},
                      TableRow{"CSB40", 7.21e-19, 1.089e-4, 69.83, 14.95},
                      TableRow{"CSB45", 9.7e-19, 1.465e-4, 93.95, 17.34}),
    [](const ::testing::TestParamInfo<TableRow>& info) { return std::string(info.param.name); });
