/* ----------------------------------------------------------------------
    cohesion vdw: Hamaker van der Waals attraction between particles and
    between particles and walls, for LIGGGHTS 3.8 granular contact models.

    Part of the CFD-DEM van der Waals suite; GPL-3.0-or-later, as LIGGGHTS.

    The force law (SPEC section 2, paper Table 1) lives in
    cfddem/vanDerWaals.h, shared with the unit tests:
        pair  F = H R* / (6 h^2),  R* = Ri Rj / (Ri + Rj)
        wall  F = H R  / (6 h^2)
    attractive along the line of centres (the wall normal for walls),
    h = surface gap floored at minSeparationDistance, zero beyond the cut-off.

    Properties (fix property/global):
        hamakerConstant        peratomtypepair  J, >= 0 (walls use their type)
        minSeparationDistance  scalar  m, default 4e-10
        cutoffWeightFraction   scalar  default 0.05: F = 0 where it falls below
                               this fraction of the lighter body's weight
                               (needs fix gravity)
        maxSeparationDistance  scalar  m, optional: the cut-off gap instead
                               of the weight criterion

    The force acts before contact, so the model implements surfacesClose
    and enlarges the neighbor contact distance (neigh_modify
    contact_distance_factor); a pair whose cut-off lies beyond that
    distance stops the run with an error saying which factor is needed.
------------------------------------------------------------------------- */

#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_VDW,vdw,9)
#else

#ifndef COHESION_MODEL_VDW_H_
#define COHESION_MODEL_VDW_H_

#include "contact_models.h"
#include "cohesion_model_base.h"
#include "global_properties.h"
#include "fix_property_global.h"
#include "fix_gravity.h"
#include "modify.h"
#include "neighbor.h"
#include "atom.h"
#include "error.h"
#include "cfddem/vanDerWaals.h"
#include <cmath>
#include <cstdio>

namespace LIGGGHTS {

namespace ContactModels {

  template<>
  class CohesionModel<COHESION_VDW> : public CohesionModelBase {

  public:
    CohesionModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
      CohesionModelBase(lmp, hsetup, cmb),
      hamaker(NULL),
      minSeparation(cfddem::vdw::defaultMinSeparation),
      cutoffWeightFraction(cfddem::vdw::defaultCutoffWeightFraction),
      maxSeparation(-1.0),
      gravity(0.0),
      fixGravity(NULL),
      tangentialReduce_(false)
    {}

    void registerSettings(Settings & settings)
    {
      settings.registerOnOff("tangential_reduce", tangentialReduce_, false);
    }

    inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

    void connectToProperties(PropertyRegistry & registry)
    {
      registry.registerProperty("hamakerConstant", &createHamakerConstant);
      registry.connect("hamakerConstant", hamaker, "cohesion_model vdw");

      const int ntypes = registry.max_type();
      bool anyCohesion = false;
      for (int i = 1; i <= ntypes; i++)
        for (int j = 1; j <= ntypes; j++)
        {
          const double H = hamaker[i][j];
          if (!std::isfinite(H) || H < 0.0)
            fail("hamakerConstant", H, "a finite value >= 0 (J)", i, j);
          anyCohesion = anyCohesion || H > 0.0;
        }

      readOptionalScalar("minSeparationDistance", minSeparation);
      if (!std::isfinite(minSeparation) || minSeparation <= 0.0)
        fail("minSeparationDistance", minSeparation, "a finite value > 0 (m)");

      readOptionalScalar("cutoffWeightFraction", cutoffWeightFraction);
      if (!std::isfinite(cutoffWeightFraction) || cutoffWeightFraction <= 0.0)
        fail("cutoffWeightFraction", cutoffWeightFraction, "a finite value > 0");

      if (readOptionalScalar("maxSeparationDistance", maxSeparation))
      {
        if (!std::isfinite(maxSeparation) || maxSeparation < minSeparation)
        {
          char need[120];
          snprintf(need, sizeof(need), "a finite value >= minSeparationDistance = %g (m)", minSeparation);
          fail("maxSeparationDistance", maxSeparation, need);
        }
      }
      else
        fixGravity = findGravity();
      gravity = 0.0;  // re-read at each run: fix gravity may have changed

      // The force acts across a gap: ask the neighbor code to hand us pairs and walls
      // that are close but not touching. Without cohesion nothing changes, so that
      // H = 0 everywhere gives the trajectories of no cohesion bit for bit.
      if (anyCohesion)
        neighbor->register_contact_dist_factor(defaultContactDistanceFactor);

      if (force->cg_active())
        error->cg(FLERR, "cohesion model vdw");
    }

    inline void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    inline void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    inline void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

    // Touching (overlap): the gap is negative, so the law uses the floor.
    inline void surfacesIntersect(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
      const double H = hamaker[sidata.itype][sidata.jtype];
      if (H == 0.0) return;

      const double Fn = attraction(sidata, H, sidata.r, true);
      if (Fn == 0.0) return;

      if (tangentialReduce_) sidata.Fn -= Fn;
      if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;
      apply(sidata, sidata.en, Fn, i_forces, j_forces);
    }

    // Close but not touching: LIGGGHTS calls this for pairs within the contact
    // distance factor and for walls within (factor - 1) R.
    inline void surfacesClose(SurfacesCloseData & scdata, ForceData & i_forces, ForceData & j_forces)
    {
      const double H = hamaker[scdata.itype][scdata.jtype];
      if (H == 0.0) return;

      const double r = std::sqrt(scdata.rsq);
      const double Fn = attraction(scdata, H, r, false);
      if (Fn == 0.0)
      {
        if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
        return;
      }

      const double rinv = 1.0 / r;
      const double en[3] = { scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv };
      scdata.has_force_update = true;
      if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
      apply(scdata, en, Fn, i_forces, j_forces);
    }

  private:
    // 1 % of the radius sum: for the paper's 580 um beads a 5.8 um margin, about
    // 300 times the largest cut-off of SPEC section 2.
    static constexpr double defaultContactDistanceFactor = 1.01;

    static MatrixProperty * createHamakerConstant(PropertyRegistry & registry, const char * caller, bool)
    {
      return MODEL_PARAMS::createPerTypePairProperty(registry, "hamakerConstant", caller);
    }

    // Magnitude of the attraction (N), zero beyond the cut-off. `r` is the centre
    // distance (pairs) or the centre-to-wall distance (walls).
    inline double attraction(const SurfacesCloseData & d, double H, double r, bool touching) const
    {
      const double * const rmass = atom->rmass;
      // Read here, not cached: other models and neigh_modify may raise it after us.
      const double contactGapFactor = neighbor->contactDistanceFactor - 1.0;
      double effRadius, gap, lighterMass, contactGap;
      if (d.is_wall)
      {
        effRadius = d.radi;
        gap = r - d.radi;
        lighterMass = rmass[d.i];
        contactGap = contactGapFactor * d.radi;
      }
      else
      {
        effRadius = cfddem::vdw::effectiveRadius(d.radi, d.radj);
        gap = r - d.radsum;
        lighterMass = std::min(rmass[d.i], rmass[d.j]);
        contactGap = contactGapFactor * d.radsum;
      }
      if (touching) gap = std::min(gap, 0.0);

      const double F = cfddem::vdw::forceMagnitude(H, effRadius, gap, minSeparation);
      if (maxSeparation >= 0.0)
      {
        if (touching && maxSeparation > contactGap) neighborRangeTooShort(d, maxSeparation, contactGap);
        return gap > maxSeparation ? 0.0 : F;
      }

      // fix gravity sets its vector in its init(), which runs after ours: read it here, once.
      if (gravity == 0.0) gravity = gravityMagnitude();
      const double weightCut = cutoffWeightFraction * lighterMass * gravity;
      // Checked on touching pairs: a pair of these sizes whose cut-off lies beyond
      // the contact distance would silently lose its force at larger gaps.
      if (touching && cfddem::vdw::forceMagnitude(H, effRadius, contactGap, minSeparation) >= weightCut)
        neighborRangeTooShort(d, cfddem::vdw::cutoffFromWeight(H, effRadius, lighterMass * gravity, cutoffWeightFraction), contactGap);
      return cfddem::vdw::withinWeightCutoff(F, lighterMass * gravity, cutoffWeightFraction) ? F : 0.0;
    }

    // Attractive: against the outward normal en (from j, or from the wall, to i).
    inline void apply(const SurfacesCloseData & d, const double * en, double Fn, ForceData & i_forces, ForceData & j_forces) const
    {
      const double scale = d.is_wall ? -Fn * d.area_ratio : -Fn;
      const double fx = scale * en[0];
      const double fy = scale * en[1];
      const double fz = scale * en[2];
      i_forces.delta_F[0] += fx;
      i_forces.delta_F[1] += fy;
      i_forces.delta_F[2] += fz;
      if (!d.is_wall)
      {
        j_forces.delta_F[0] -= fx;
        j_forces.delta_F[1] -= fy;
        j_forces.delta_F[2] -= fz;
      }
    }

    // Reads an optional scalar property; returns whether it was given.
    bool readOptionalScalar(const char * name, double & value)
    {
      FixPropertyGlobal * property = static_cast<FixPropertyGlobal *>(
          modify->find_fix_property(name, "property/global", "scalar", 0, 0, "cohesion_model vdw", false));
      if (!property) return false;
      value = property->compute_scalar();
      return true;
    }

    FixGravity * findGravity()
    {
      FixGravity * fix = static_cast<FixGravity *>(modify->find_fix_style("gravity", 0));
      if (!fix)
        error->all(FLERR, "cohesion model vdw: the cut-off from cutoffWeightFraction needs the "
                          "particle weight, but the input has no 'fix gravity'. Add one, or give the "
                          "cut-off gap with 'fix ... property/global maxSeparationDistance scalar <m>'");
      return fix;
    }

    double gravityMagnitude() const
    {
      double g[3];
      fixGravity->get_gravity(g);
      const double magnitude = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      if (!std::isfinite(magnitude) || magnitude <= 0.0)
        error->one(FLERR, "cohesion model vdw: fix gravity has zero or undefined magnitude at "
                          "the first step; the cutoffWeightFraction criterion needs a constant gravity. "
                          "Give maxSeparationDistance instead");
      return magnitude;
    }

    void fail(const char * property, double value, const char * required, int itype = 0, int jtype = 0)
    {
      char msg[400];
      if (itype > 0)
        snprintf(msg, sizeof(msg), "cohesion model vdw: %s for atom types %d and %d is %g; it must be %s",
                 property, itype, jtype, value, required);
      else
        snprintf(msg, sizeof(msg), "cohesion model vdw: %s is %g; it must be %s", property, value, required);
      error->all(FLERR, msg);
    }

    void neighborRangeTooShort(const SurfacesCloseData & d, double cutoff, double contactGap) const
    {
      const double lengthScale = d.is_wall ? d.radi : d.radsum;
      char msg[500];
      snprintf(msg, sizeof(msg),
               "cohesion model vdw: the van der Waals cut-off gap %g m (atom types %d and %d, radii %g %g m) "
               "exceeds the contact distance %g m the neighbor lists cover; use "
               "'neigh_modify contact_distance_factor %.6g' or larger",
               cutoff, d.itype, d.jtype, d.radi, d.is_wall ? 0.0 : d.radj, contactGap,
               1.0 + 1.1 * cutoff / lengthScale);
      error->one(FLERR, msg);
    }

    double ** hamaker;
    double minSeparation;
    double cutoffWeightFraction;
    double maxSeparation;        // < 0: weight criterion
    mutable double gravity;      // |g| of fix gravity, read at the first force evaluation
    FixGravity * fixGravity;
    bool tangentialReduce_;
  };

}

}

#endif // COHESION_MODEL_VDW_H_
#endif
