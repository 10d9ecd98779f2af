/* ----------------------------------------------------------------------
    The paper's contact law in one pass: a pair loop for

        pair_style gran model hooke/stiffness tangential history cohesion vdw

    that evaluates the surface, normal, cohesion and tangential models of LIGGGHTS 3.8
    (surface_model_default.h, normal_model_hooke_stiffness.h, cohesion_model_vdw.h,
    tangential_model_history.h) inline, in the same operations in the same order, so that
    forces, torques and shear histories equal the stock path's bit for bit.

    Part of the CFD-DEM van der Waals suite; GPL-3.0-or-later, as LIGGGHTS.

    Why: the stock loop (pair_gran_base.h) fills a SurfacesIntersectData of some 40 fields
    for every neighbour and passes it through five model calls that each read it back from
    memory; measured, 85 % of the DEM's time is that loop. Here each neighbour costs its
    distance test, and a contact its law in registers.

    Setting (on the pair_style line, after the models):
        contact_path fused|stock   fused (default): this loop; stock: LIGGGHTS' own, for
                               comparison (benchmarks/dem_speed) and the equality tests.
    The fused loop covers the cases' settings. Where an input asks for something it does
    not evaluate (energy tracking, heating, limitForce, absolute_damping, tangential_damping
    off, rigid bodies, multicontact, fix insert/stream/predefined, compute pair/gran/local,
    contact force storage, per-type masses), the stock path runs and the log says why.
    The walls (fix wall/gran) keep the stock path: they are 7 % of the DEM's time.
------------------------------------------------------------------------- */

#ifndef PAIR_GRAN_FUSED_H_
#define PAIR_GRAN_FUSED_H_

#include "pair_gran_base.h"
#include "normal_model_hooke_stiffness.h"
#include "tangential_model_history.h"
#include "cohesion_model_vdw.h"
#include "update.h"
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace LIGGGHTS {

namespace PairStyles {

  // The pair style class the factory makes for a contact model (granular_styles.h, patch
  // 0007): LIGGGHTS' Granular unless a fused loop exists for that model.
  template<typename CModel>
  struct PairStyleFor { typedef Granular<CModel> type; };

  typedef ContactModels::GranStyle<ContactModels::HOOKE_STIFFNESS, ContactModels::TANGENTIAL_HISTORY,
                                   ContactModels::COHESION_VDW, ContactModels::ROLLING_OFF,
                                   ContactModels::SURFACE_DEFAULT> HookeHistoryVdwStyle;
  typedef ContactModels::ContactModel<HookeHistoryVdwStyle> HookeHistoryVdwModel;

  class FusedHookeHistoryVdw : public Granular<HookeHistoryVdwModel> {
    typedef Granular<HookeHistoryVdwModel> Stock;

    // The models' settings, parsed from the same pair_style line as the stock models', so
    // that the fused loop knows whether it covers them (their flags are protected members).
    struct NoHistory : IContactHistorySetup {
      int add_history_value(std::string, std::string) { return 0; }
    };
    struct NormalOptions : ContactModels::NormalModel<ContactModels::HOOKE_STIFFNESS> {
      NormalOptions(LAMMPS * lmp, IContactHistorySetup * h) : NormalModel(lmp, h, NULL) {}
      const char * unsupported() const {
        if (!tangential_damping) return "tangential_damping off";
        if (absolute_damping) return "absolute_damping on";
        if (limitForce) return "limitForce on";
        if (elasticpotflag_) return "computeElasticPotential on";
        if (dissipatedflag_) return "computeDissipatedEnergy on";
        return NULL;
      }
    };
    struct TangentialOptions : ContactModels::TangentialModel<ContactModels::TANGENTIAL_HISTORY> {
      TangentialOptions(LAMMPS * lmp, IContactHistorySetup * h) : TangentialModel(lmp, h, NULL) {}
      const char * unsupported() const {
        if (heating || heating_track) return "heating_tangential_history or heating_tracking on";
        return NULL;
      }
    };

    struct PairCoefficients { double kn, kt, gamman, gammat, mu; bool cohesive; };

  public:
    FusedHookeHistoryVdw(LAMMPS * lmp, PairGran * parent, const int64_t hash) :
      Stock(lmp, parent, hash),
      lmp_(lmp),
      normalOptions_(lmp, &noHistory_),
      tangentialOptions_(lmp, &noHistory_),
      cohesion_(lmp, &noHistory_, NULL),
      // the tangential model, the last of the stock models' constructors to add history,
      // added its three shear values just now
      shearOffset_(parent->dnum_pair() - 3),
      fused_(true),
      k_n(NULL), k_t(NULL), gamma_n(NULL), gamma_t(NULL), coeffFrict(NULL), stride_(0)
    {}

    virtual void settings(int nargs, char ** args, IContactHistorySetup * hsetup)
    {
      std::vector<char *> rest;
      fused_ = true;
      for (int k = 0; k < nargs; k++)
      {
        if (strcmp(args[k], "contact_path") != 0) { rest.push_back(args[k]); continue; }
        if (k + 1 >= nargs || (strcmp(args[k + 1], "fused") != 0 && strcmp(args[k + 1], "stock") != 0))
          lmp_->error->all(FLERR, (std::string("pair gran: contact_path is '") + (k + 1 < nargs ? args[k + 1] : "")
                             + "'; it must be fused or stock").c_str());
        fused_ = strcmp(args[++k], "fused") == 0;
      }
      Stock::settings((int)rest.size(), rest.data(), hsetup);

      // the stock models accepted these arguments, so the same models here do too
      Settings mirror(lmp_);
      normalOptions_.registerSettings(mirror);
      tangentialOptions_.registerSettings(mirror);
      cohesion_.registerSettings(mirror);
      why_ = "";
      if (!mirror.parseArguments((int)rest.size(), rest.data()))
        why_ = "its settings: " + mirror.error_message;
      else if (normalOptions_.unsupported())
        why_ = normalOptions_.unsupported();
      else if (tangentialOptions_.unsupported())
        why_ = tangentialOptions_.unsupported();
      reported_.clear();
    }

    virtual void init_granular()
    {
      Stock::init_granular();
      PropertyRegistry & registry = lmp_->force->registry;
      registry.connect("k_n", k_n, "pair gran contact_path fused");
      registry.connect("k_t", k_t, "pair gran contact_path fused");
      registry.connect("gamman", gamma_n, "pair gran contact_path fused");
      registry.connect("gammat", gamma_t, "pair gran contact_path fused");
      registry.connect("coeffFrict", coeffFrict, "pair gran contact_path fused");
      cohesion_.connectToProperties(registry);

      // per type pair, as the stock models read them (k / nktv2p: the same division); the
      // registry holds the properties of the types in use (max_type: a collective call,
      // and a loop over the atoms, so here, once a run)
      stride_ = registry.max_type() + 1;
      const double nktv2p = lmp_->force->nktv2p;
      coefficients_.resize(stride_ * stride_);
      for (int it = 1; it < stride_; it++)
        for (int jt = 1; jt < stride_; jt++)
        {
          PairCoefficients & c = coefficients_[it * stride_ + jt];
          c.kn = k_n[it][jt] / nktv2p;
          c.kt = k_t[it][jt] / nktv2p;
          c.gamman = gamma_n[it][jt];
          c.gammat = gamma_t[it][jt];
          c.mu = coeffFrict[it][jt];
          c.cohesive = cohesion_.acts(it, jt);
        }
    }

    virtual void compute_force(PairGran * pg, int eflag, int vflag, int addflag)
    {
      const char * const why = stockReason(pg, addflag);
      report(why);
      if (why) { Stock::compute_force(pg, eflag, vflag, addflag); return; }
      fusedForce(pg, eflag, vflag);
    }

  private:
    // Why this step needs the stock path (what the fused loop does not evaluate), or NULL.
    const char * stockReason(PairGran * pg, int addflag)
    {
      if (!fused_) return "contact_path stock";
      if (!why_.empty()) return why_.c_str();
      if (!pg->listgranhistory || shearOffset_ < 0) return "no contact history";
      if (!lmp_->atom->rmass || !lmp_->atom->sphere_flag || lmp_->atom->shapetype_flag) return "not spheres with per-atom masses";
      if (pg->fr_pair()) return "rigid bodies (fix rigid)";
      if (pg->storeSumDelta()) return "surface multicontact";
      if (pg->store_sum_normal_force()) return "the summed normal force is stored";
      if (pg->storeContactForces() || pg->storeContactForcesStress()) return "contact forces are stored";
      if (pg->cpl() && addflag) return "compute pair/gran/local";
      for (int k = 0; k < lmp_->modify->n_fixes_style("insert/stream/predefined"); k++)
        if (static_cast<FixInsertStreamPredefined *>(lmp_->modify->find_fix_style("insert/stream/predefined", k))->has_inserted())
          return "fix insert/stream/predefined";
      return NULL;
    }

    // On screen and in the log, when it changes: which path runs, and why the stock one.
    void report(const char * why)
    {
      const std::string line = why ? std::string("pair gran: contact path stock (") + why + ")\n"
                                   : std::string("pair gran: contact path fused (hooke/stiffness, tangential "
                                                 "history, cohesion vdw in one pass)\n");
      if (line == reported_) return;
      reported_ = line;
      if (lmp_->comm->me != 0) return;
      if (lmp_->screen) fputs(line.c_str(), lmp_->screen);
      if (lmp_->logfile) fputs(line.c_str(), lmp_->logfile);
    }

    // Stock: pair_gran_base.h's loop with the four models' surfacesIntersect and
    // surfacesClose; each expression below is theirs, in their order (see the file head).
    void fusedForce(PairGran * pg, int eflag, int vflag)
    {
      if (eflag || vflag)
        pg->ev_setup(eflag, vflag);
      else
        pg->evflag = pg->vflag_fdotr = 0;

      const int inum = pg->list->inum;
      if (inum == 0) return;
      const int * const ilist = pg->list->ilist;
      const int * const numneigh = pg->list->numneigh;
      int ** const firstneigh = pg->list->firstneigh;
      int ** const first_contact_flag = pg->listgranhistory->firstneigh;
      double ** const first_contact_hist = pg->listgranhistory->firstdouble;
      const int dnum = pg->dnum();

      Atom * const atom = lmp_->atom;
      // LAMMPS' per-atom vectors are contiguous (memory->create): the j atom's row is read
      // from the first row's address, not through the array of row pointers, which would
      // cost a cache line of its own per neighbour and vector
      const double * const x = atom->x[0];
      const double * const v = atom->v[0];
      double * const f = atom->f[0];
      const double * const omega = atom->omega[0];
      double * const torque = atom->torque[0];
      const double * const radius = atom->radius;
      const double * const rmass = atom->rmass;
      const int * const type = atom->type;
      const int * const mask = atom->mask;
      const int nlocal = atom->nlocal;
      const int newton_pair = lmp_->force->newton_pair;
      const int freeze_group_bit = pg->freeze_group_bit();
      const bool computeflag = pg->computeflag();
      const bool update_history = computeflag && pg->shearupdate();
      const bool evflag = pg->evflag;
      const double dt = lmp_->update->dt;
      const double contactDistanceMultiplier =
          lmp_->neighbor->contactDistanceFactor * lmp_->neighbor->contactDistanceFactor;

      const int stride = stride_;

      ContactModels::SurfacesCloseData pair;  // the fields the cohesion model reads

      for (int ii = 0; ii < inum; ii++)
      {
        const int i = ilist[ii];
        const double xtmp = x[3 * i];
        const double ytmp = x[3 * i + 1];
        const double ztmp = x[3 * i + 2];
        const double radi = radius[i];
        const int itype = type[i];
        int * const contact_flags = first_contact_flag[i];
        double * const all_contact_hist = first_contact_hist[i];
        const int * const jlist = firstneigh[i];
        const int jnum = numneigh[i];
        const PairCoefficients * const coefficientsOfI = &coefficients_[itype * stride];
        pair.i = i;
        pair.itype = itype;
        pair.radi = radi;

        for (int jj = 0; jj < jnum; jj++)
        {
          const int j = jlist[jj] & NEIGHMASK;
          const double delx = xtmp - x[3 * j];
          const double dely = ytmp - x[3 * j + 1];
          const double delz = ztmp - x[3 * j + 2];
          const double rsq = delx * delx + dely * dely + delz * delz;
          const double radj = radius[j];
          const double radsum = radi + radj;

          const bool touching = rsq < radsum * radsum;
          if (!touching && !(rsq < contactDistanceMultiplier * radsum * radsum)) continue;

          const int jtype = type[j];
          const PairCoefficients & c = coefficientsOfI[jtype];
          int & flags = contact_flags[jj];
          double * const shear = &all_contact_hist[dnum * jj + shearOffset_];
          pair.j = j;
          pair.jtype = jtype;
          pair.radj = radj;
          pair.radsum = radsum;
          double Fi[3];

          if (!touching)
          {
            // surfacesClose: the normal model marks the pair, the cohesion model pulls
            // across the gap, the tangential model forgets the shear
            flags |= CONTACT_NORMAL_MODEL;
            bool attracts = false;
            if (c.cohesive)
            {
              const double r = sqrt(rsq);
              const double Fvdw = cohesion_.gapForce(pair, r - radsum);
              if (Fvdw == 0.0)
                flags &= ~CONTACT_COHESION_MODEL;
              else
              {
                const double rinv = 1.0 / r;
                const double scale = -Fvdw;
                Fi[0] = scale * (delx * rinv);
                Fi[1] = scale * (dely * rinv);
                Fi[2] = scale * (delz * rinv);
                flags |= CONTACT_COHESION_MODEL;
                attracts = true;
              }
            }
            flags &= ~CONTACT_TANGENTIAL_MODEL;
            shear[0] = 0.0;
            shear[1] = 0.0;
            shear[2] = 0.0;
            if (attracts)
              addPairForce(pg, f, NULL, i, j, Fi, NULL, NULL, delx, dely, delz, computeflag, newton_pair, nlocal, evflag);
            continue;
          }

          // surface model default: the normal, the overlap, the relative velocity at the
          // contact point
          const double r = sqrt(rsq);
          const double rinv = 1.0 / r;
          const double enx = delx * rinv;
          const double eny = dely * rinv;
          const double enz = delz * rinv;
          const double mi = rmass[i];
          const double mj = rmass[j];
          double meff = mi * mj / (mi + mj);
          if (mask[i] & freeze_group_bit) meff = mj;
          if (mask[j] & freeze_group_bit) meff = mi;
          const double vr1 = v[3 * i] - v[3 * j];
          const double vr2 = v[3 * i + 1] - v[3 * j + 1];
          const double vr3 = v[3 * i + 2] - v[3 * j + 2];
          const double vn = vr1 * enx + vr2 * eny + vr3 * enz;
          const double vt1 = vr1 - vn * enx;
          const double vt2 = vr2 - vn * eny;
          const double vt3 = vr3 - vn * enz;
          const double deltan = radsum - r;
          const double cri = radi - 0.5 * deltan;
          const double crj = radj - 0.5 * deltan;
          const double * const wi = omega + 3 * i;
          const double * const wj = omega + 3 * j;
          const double wr1 = (cri * wi[0] + crj * wj[0]) * rinv;
          const double wr2 = (cri * wi[1] + crj * wj[1]) * rinv;
          const double wr3 = (cri * wi[2] + crj * wj[2]) * rinv;
          const double vtr1 = vt1 - (delz * wr2 - dely * wr3);
          const double vtr2 = vt2 - (delx * wr3 - delz * wr1);
          const double vtr3 = vt3 - (dely * wr1 - delx * wr2);

          // normal model hooke/stiffness: spring and dashpot
          flags |= CONTACT_NORMAL_MODEL;
          const double kt = c.kt;
          const double Fn = -(meff * c.gamman) * vn + c.kn * deltan;
          Fi[0] = Fn * enx;
          Fi[1] = Fn * eny;
          Fi[2] = Fn * enz;

          // cohesion vdw: the capped attraction, and the normal force friction takes
          double frictionFn = Fn;
          if (c.cohesive)
          {
            const double Fvdw = cohesion_.touchingForce(pair);
            if (Fvdw != 0.0)
            {
              frictionFn = cohesion_.frictionNormalForce(Fn, Fvdw);
              flags |= CONTACT_COHESION_MODEL;
              const double scale = -Fvdw;
              Fi[0] += scale * enx;
              Fi[1] += scale * eny;
              Fi[2] += scale * enz;
            }
          }

          // tangential model history: the shear spring, its Coulomb limit and dashpot
          flags |= CONTACT_TANGENTIAL_MODEL;
          if (update_history)
          {
            shear[0] += vtr1 * dt;
            shear[1] += vtr2 * dt;
            shear[2] += vtr3 * dt;
            const double rsht = shear[0] * enx + shear[1] * eny + shear[2] * enz;
            shear[0] -= rsht * enx;
            shear[1] -= rsht * eny;
            shear[2] -= rsht * enz;
          }
          const double shrmag = sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
          double Ft1 = -(kt * shear[0]);
          double Ft2 = -(kt * shear[1]);
          double Ft3 = -(kt * shear[2]);
          const double Ft_shear = kt * shrmag;
          const double Ft_friction = c.mu * fabs(frictionFn);
          if (Ft_shear > Ft_friction)
          {
            if (shrmag != 0.0)
            {
              const double ratio = Ft_friction / Ft_shear;
              Ft1 *= ratio;
              Ft2 *= ratio;
              Ft3 *= ratio;
              if (update_history)
              {
                shear[0] = -Ft1 / kt;
                shear[1] = -Ft2 / kt;
                shear[2] = -Ft3 / kt;
              }
            }
            else
              Ft1 = Ft2 = Ft3 = 0.0;
          }
          else
          {
            const double gammat = meff * c.gammat;
            Ft1 -= gammat * vtr1;
            Ft2 -= gammat * vtr2;
            Ft3 -= gammat * vtr3;
          }
          const double tor1 = eny * Ft3 - enz * Ft2;
          const double tor2 = enz * Ft1 - enx * Ft3;
          const double tor3 = enx * Ft2 - eny * Ft1;
          Fi[0] += Ft1;
          Fi[1] += Ft2;
          Fi[2] += Ft3;

          const double Ti[3] = { -cri * tor1, -cri * tor2, -cri * tor3 };
          const double Tj[3] = { -crj * tor1, -crj * tor2, -crj * tor3 };
          addPairForce(pg, f, torque, i, j, Fi, Ti, Tj, delx, dely, delz, computeflag, newton_pair, nlocal, evflag);
        }
      }
    }

    // The pair's force on i and -F on j (exactly the stock's sum for j: the same terms
    // negated, and rounding is symmetric in sign), the torques where given, as the stock's
    // force_update and ev_tally_xyz do.
    static inline void addPairForce(PairGran * pg, double * f, double * torque, int i, int j, const double * Fi,
                                    const double * Ti, const double * Tj, double delx, double dely, double delz,
                                    bool computeflag, int newton_pair, int nlocal, bool evflag)
    {
      if (computeflag)
      {
        const double relax_i = pg->relax(i);
        for (int k = 0; k < 3; k++) f[3 * i + k] += relax_i * Fi[k];
        if (torque)
          for (int k = 0; k < 3; k++) torque[3 * i + k] += relax_i * Ti[k];
        if (newton_pair || j < nlocal)
        {
          const double relax_j = pg->relax(j);
          for (int k = 0; k < 3; k++) f[3 * j + k] += relax_j * -Fi[k];
          if (torque)
            for (int k = 0; k < 3; k++) torque[3 * j + k] += relax_j * Tj[k];
        }
      }
      if (evflag)
        pg->ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, Fi[0], Fi[1], Fi[2], delx, dely, delz);
    }

    LAMMPS * const lmp_;  // Granular keeps its Pointers private
    NoHistory noHistory_;
    NormalOptions normalOptions_;
    TangentialOptions tangentialOptions_;
    ContactModels::CohesionModel<ContactModels::COHESION_VDW> cohesion_;  // the law's own instance
    int shearOffset_;
    bool fused_;        // contact_path fused
    std::string why_;   // a setting the fused loop does not evaluate, or empty
    std::string reported_;  // the last line report() printed
    double ** k_n;      // the registry's matrices, as the stock models read them
    double ** k_t;
    double ** gamma_n;
    double ** gamma_t;
    double ** coeffFrict;
    std::vector<PairCoefficients> coefficients_;  // [itype * stride_ + jtype]
    int stride_;        // max_type + 1 of the registry
  };

  template<>
  struct PairStyleFor<HookeHistoryVdwModel> { typedef FusedHookeHistoryVdw type; };

}

}

#endif // PAIR_GRAN_FUSED_H_
