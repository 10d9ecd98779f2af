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
        realNormalStiffness    scalar  N/m, optional: stiffness-consistent
                               cohesion (SPEC section 2, Contact-scale readings;
                               Kobayashi et al. 2013). A soft linear spring k_n
                               holding a contact at F stores F^2 / (2 k_n), far more
                               than the real, stiff contact k_real does, so soft beds
                               stick too easily. The law of each pair is scaled by
                               sqrt(k_n / k_real), k_n that pair's `kn` (normal model
                               hooke/stiffness), so that a contact held by F_max
                               stores the energy of the real one; the cut-off then
                               follows the scaled force. Printed per pair at setup.

    Setting (after `cohesion vdw`):
        tangential_reduce on|off   off (default): the Coulomb limit is mu times the
                               contact (spring + dashpot) force, which this model
                               leaves alone (SPEC section 2, Table 1's reading).
                               on: mu times the net normal force, max(F_contact -
                               F_vdw, 0). LIGGGHTS' own cohesion models take
                               |F_contact - F_vdw|, which gives a contact pulled
                               apart (net tension) a friction it does not have;
                               here such a contact slides freely.

    The force acts before contact, so the model implements surfacesClose
    and enlarges the neighbor contact distance (neigh_modify
    contact_distance_factor, 1.01 unless set larger); a pair whose cut-off
    lies beyond that distance stops the run with an error saying which
    factor is needed.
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
#include "comm.h"
#include "error.h"
#include "cfddem/vanDerWaals.h"
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace LIGGGHTS {

namespace ContactModels {

  template<>
  class CohesionModel<COHESION_VDW> : public CohesionModelBase {

  public:
    CohesionModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
      CohesionModelBase(lmp, hsetup, cmb),
      hamaker(NULL),
      typeStride(0),
      minSeparation(cfddem::vdw::defaultMinSeparation),
      cutoffWeightFraction(cfddem::vdw::defaultCutoffWeightFraction),
      maxSeparation(-1.0),
      gravity(0.0),
      maxHamaker(0.0),
      realStiffness(0.0),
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

      readOptionalScalar("minSeparationDistance", minSeparation);
      if (!std::isfinite(minSeparation) || minSeparation <= 0.0)
        fail("minSeparationDistance", minSeparation, "a finite value > 0 (m)");

      // LIGGGHTS reads the pairs of the types in use (particles and walls).
      typeStride = registry.max_type() + 1;
      laws.assign(typeStride * typeStride, cfddem::vdw::HamakerLaw());
      const std::vector<double> scales = stiffnessScales();
      reportStiffnessScales(scales);
      bool anyCohesion = false;
      for (int i = 1; i < typeStride; i++)
        for (int j = 1; j < typeStride; j++)
        {
          const double H = hamaker[i][j];
          if (!std::isfinite(H) || H < 0.0)
            fail("hamakerConstant", H, "a finite value >= 0 (J)", i, j);
          laws[i * typeStride + j] = cfddem::vdw::HamakerLaw(H * scales[i * typeStride + j], minSeparation);
          anyCohesion = anyCohesion || H > 0.0;
        }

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
        gravity = gravityMagnitude();

      maxHamaker = 0.0;
      for (size_t k = 0; k < laws.size(); k++) maxHamaker = std::max(maxHamaker, laws[k].hamaker());

      // The force acts across a gap: ask the neighbor code to hand us pairs and walls
      // that are close but not touching. Without cohesion nothing changes, so that
      // H = 0 everywhere gives the trajectories of no cohesion bit for bit.
      if (anyCohesion)
        neighbor->register_contact_dist_factor(contactDistanceFactorNeeded());

      if (force->cg_active())
        error->cg(FLERR, "cohesion model vdw");
    }

    // Stiffness-consistent cohesion (realNormalStiffness): the scale sqrt(k_n / k_real) of
    // each pair's law, from the normal model's kn; 1 everywhere when not asked for.
    std::vector<double> stiffnessScales()
    {
      std::vector<double> scales(typeStride * typeStride, 1.0);
      if (!readOptionalScalar("realNormalStiffness", realStiffness)) return scales;
      if (!std::isfinite(realStiffness) || realStiffness <= 0.0)
        fail("realNormalStiffness", realStiffness, "a finite value > 0 (N/m)");
      FixPropertyGlobal * kn = static_cast<FixPropertyGlobal *>(
          modify->find_fix_property("kn", "property/global", "peratomtypepair", 0, 0, "cohesion_model vdw", false));
      if (!kn)
        error->all(FLERR, "cohesion model vdw: realNormalStiffness scales the cohesion by sqrt(k_n / k_real) of a "
                          "linear spring, but the input has no 'fix property/global kn peratomtypepair' (normal "
                          "model hooke/stiffness)");
      for (int i = 1; i < typeStride; i++)
        for (int j = 1; j < typeStride; j++)
        {
          const double k = (i <= kn->size_array_rows && j <= kn->size_array_cols) ? kn->compute_array(i - 1, j - 1) : 0.0;
          if (!(k > 0.0))
            fail("kn (realNormalStiffness needs it)", k, "a finite value > 0 (N/m)", i, j);
          scales[i * typeStride + j] = std::sqrt(k / realStiffness);
        }
      return scales;
    }

    // The scaled laws at setup, on screen and in the log: k_n, the scale and H. The pair
    // style and every wall fix hold a model of their own and set up at every run, so a
    // report the same as the last one is not printed again.
    void reportStiffnessScales(const std::vector<double> & scales) const
    {
      if (realStiffness <= 0.0 || comm->me != 0) return;
      std::string report;
      for (int i = 1; i < typeStride; i++)
        for (int j = i; j < typeStride; j++)
        {
          const double H = hamaker[i][j];
          if (!(H > 0.0)) continue;
          const double s = scales[i * typeStride + j];
          char line[400];
          snprintf(line, sizeof(line),
                   "cohesion vdw: stiffness-consistent cohesion, atom types %d %d: k_n %g N/m, k_real %g N/m: "
                   "the force scaled by sqrt(k_n / k_real) = %.4g, H %g J acts as %.4g J\n",
                   i, j, s * s * realStiffness, realStiffness, s, H, H * s);
          report += line;
        }
      static std::string lastReport;
      if (report == lastReport) return;
      lastReport = report;
      if (screen) fputs(report.c_str(), screen);
      if (logfile) fputs(report.c_str(), logfile);
    }

    inline void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    inline void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    inline void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

    // Touching (overlap): the gap is below the floor, so the force is the capped one.
    inline void surfacesIntersect(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
      if (!acts(sidata.itype, sidata.jtype)) return;
      const double Fn = touchingForce(sidata);
      if (Fn == 0.0) return;

      sidata.Fn = frictionNormalForce(sidata.Fn, Fn);  // the normal force friction takes
      if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;
      apply(sidata, sidata.en, Fn, i_forces, j_forces);
    }

    // Close but not touching: LIGGGHTS calls this for pairs within the contact
    // distance factor times the radius sum, and for walls within (factor - 1) R.
    inline void surfacesClose(SurfacesCloseData & scdata, ForceData & i_forces, ForceData & j_forces)
    {
      if (!acts(scdata.itype, scdata.jtype)) return;

      const double r = std::sqrt(scdata.rsq);
      const double Fn = gapForce(scdata, r - (scdata.is_wall ? scdata.radi : scdata.radsum));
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

    // The law in plain calls, for a pair loop that evaluates the whole contact law in one
    // pass (pair_gran_fused.h); surfacesIntersect and surfacesClose are built from them.

    // Whether these atom types attract at all (H > 0).
    inline bool acts(int itype, int jtype) const { return laws[itype * typeStride + jtype].active(); }

    // The attraction of a touching pair or wall contact (gap below the floor), 0 where the
    // cut-off drops it. The hot path of a dense bed: no division beyond R*, no square root.
    inline double touchingForce(const SurfacesCloseData & d) const
    {
      const cfddem::vdw::HamakerLaw & law = lawFor(d);
      const double effRadius = effectiveRadius(d);
      if (neighbor->ago == 0)
        checkNeighborRange(law, effRadius, d.is_wall ? d.radi : d.radsum, d);
      if (!keeps(law, effRadius, 0.0, d)) return 0.0;
      return law.maxForce(effRadius);
    }

    // The attraction across a surface gap > 0, 0 where the cut-off drops it.
    inline double gapForce(const SurfacesCloseData & d, double gap) const
    {
      const cfddem::vdw::HamakerLaw & law = lawFor(d);
      const double effRadius = effectiveRadius(d);
      if (neighbor->ago == 0) checkNeighborRange(law, effRadius, d.is_wall ? d.radi : d.radsum, d);
      if (!keeps(law, effRadius, gap, d)) return 0.0;
      return law.force(effRadius, gap);
    }

    // The normal force the Coulomb limit takes, of a contact force Fc held by Fvdw: Fc
    // (tangential_reduce off), or the net max(Fc - Fvdw, 0), never a negative limit.
    inline double frictionNormalForce(double contactForce, double vdwForce) const
    {
      return tangentialReduce_ ? std::max(contactForce - vdwForce, 0.0) : contactForce;
    }

  private:
    // Before any particle exists: 1 % of the radius sum, for the paper's 580 um beads a
    // 5.8 um margin, about 300 times the largest cut-off of SPEC section 2.
    static constexpr double defaultContactDistanceFactor = 1.01;

    static MatrixProperty * createHamakerConstant(PropertyRegistry & registry, const char * caller, bool)
    {
      return MODEL_PARAMS::createPerTypePairProperty(registry, "hamakerConstant", caller);
    }

    inline const cfddem::vdw::HamakerLaw & lawFor(const SurfacesCloseData & d) const
    {
      return laws[d.itype * typeStride + d.jtype];
    }

    // R* of the pair; a wall is a sphere of infinite radius, R* = R.
    static inline double effectiveRadius(const SurfacesCloseData & d)
    {
      return d.is_wall ? d.radi : cfddem::vdw::effectiveRadius(d.radi, d.radj);
    }

    // Whether the cut-off keeps the force at this gap: the given maxSeparationDistance,
    // or F >= cutoffWeightFraction * weight of the lighter body (SPEC section 2).
    inline bool keeps(const cfddem::vdw::HamakerLaw & law, double effRadius, double gap,
                      const SurfacesCloseData & d) const
    {
      if (maxSeparation >= 0.0) return gap <= maxSeparation;
      return law.reaches(effRadius, gap, cutoffWeightFraction * lighterWeight(d));
    }

    inline double lighterWeight(const SurfacesCloseData & d) const
    {
      const double * const rmass = atom->rmass;
      const double mass = d.is_wall ? rmass[d.i] : std::min(rmass[d.i], rmass[d.j]);
      return mass * gravity;
    }

    // Contact distance factor that covers the cut-off of every particle present, with
    // 50 % margin: the worst case is a particle and a wall, and among particles the one
    // with the smallest R m (the cut-off gap over R grows as 1/sqrt(R m)). Particles
    // inserted later are covered by checkNeighborRange, which names the factor needed.
    double contactDistanceFactorNeeded() const
    {
      const double * const radius = atom->radius;
      const double * const rmass = atom->rmass;
      double local[2] = { 1e300, 1e300 };  // min R, min R m
      for (int i = 0; i < atom->nlocal; i++)
      {
        local[0] = std::min(local[0], radius[i]);
        local[1] = std::min(local[1], radius[i] * rmass[i]);
      }
      double global[2];
      MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, world);
      if (global[0] >= 1e300) return defaultContactDistanceFactor;  // no particles yet

      double gapOverRadius;
      if (maxSeparation >= 0.0)
        gapOverRadius = maxSeparation / global[0];
      else  // wall: h_cut / R = sqrt(H R / (6 f m g)) / R
        gapOverRadius = std::sqrt(maxHamaker / (6.0 * cutoffWeightFraction * gravity * global[1]));
      return 1.0 + 1.5 * gapOverRadius;
    }

    // A pair of these sizes whose cut-off lies beyond the distance the neighbor lists
    // hand to surfacesClose would silently lose its force at larger gaps. Every pair
    // that comes near passes through here first, so checking here catches it.
    inline void checkNeighborRange(const cfddem::vdw::HamakerLaw & law, double effRadius,
                                   double lengthScale, const SurfacesCloseData & d) const
    {
      // Read here, not cached: other models and neigh_modify may raise it after us.
      const double contactGap = (neighbor->contactDistanceFactor - 1.0) * lengthScale;
      if (maxSeparation >= 0.0)
      {
        if (maxSeparation > contactGap) neighborRangeTooShort(d, maxSeparation, contactGap);
      }
      else if (law.reaches(effRadius, contactGap, cutoffWeightFraction * lighterWeight(d)))
        neighborRangeTooShort(d, cfddem::vdw::cutoffFromWeight(law.hamaker(), effRadius, lighterWeight(d),
                                                             cutoffWeightFraction), contactGap);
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

    // |g| of the input's fix gravity. Its vector is set in its init(), which LIGGGHTS runs
    // after ours; that init() only looks things up and is idempotent, so we run it first.
    double gravityMagnitude()
    {
      FixGravity * fixGravity = static_cast<FixGravity *>(modify->find_fix_style("gravity", 0));
      if (!fixGravity)
        error->all(FLERR, "cohesion model vdw: the cut-off from cutoffWeightFraction needs the "
                          "particle weight, but the input has no 'fix gravity'. Add one, or give the "
                          "cut-off gap with 'fix ... property/global maxSeparationDistance scalar <m>'");
      fixGravity->init();
      double g[3];
      fixGravity->get_gravity(g);
      const double magnitude = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      if (!std::isfinite(magnitude) || magnitude <= 0.0)
        error->all(FLERR, "cohesion model vdw: fix gravity has zero or variable magnitude; the "
                          "cutoffWeightFraction criterion needs a constant gravity. Give "
                          "maxSeparationDistance instead");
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

    double ** hamaker;           // the registry's matrix (it keeps our address: a member)
    std::vector<cfddem::vdw::HamakerLaw> laws;  // per (itype, jtype), row stride typeStride
    int typeStride;
    double minSeparation;
    double cutoffWeightFraction;
    double maxSeparation;        // < 0: weight criterion
    double gravity;              // |g| of fix gravity (weight criterion only)
    double maxHamaker;           // of the laws in use (scaled)
    double realStiffness;        // N/m, realNormalStiffness; 0: not given
    bool tangentialReduce_;
  };

}

}

#endif // COHESION_MODEL_VDW_H_
#endif
