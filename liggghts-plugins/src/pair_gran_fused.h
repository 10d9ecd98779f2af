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
    The walls (fix wall/gran) keep the stock path: they are 1.5 % of the DEM's time.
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
      reported_(false),
      k_n(NULL), k_t(NULL), gamma_n(NULL), gamma_t(NULL), coeffFrict(NULL)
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
      reported_ = false;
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

    // Once per setting, on screen and in the log: which path runs, and why the stock one.
    void report(const char * why)
    {
      if (reported_) return;
      reported_ = true;
      if (lmp_->comm->me != 0) return;
      const std::string line = why ? std::string("pair gran: contact path stock (") + why + ")\n"
                                   : std::string("pair gran: contact path fused (hooke/stiffness, tangential "
                                                 "history, cohesion vdw in one pass)\n");
      if (lmp_->screen) fputs(line.c_str(), lmp_->screen);
      if (lmp_->logfile) fputs(line.c_str(), lmp_->logfile);
    }

    // Stock: pair_gran_base.h's loop with the four models' surfacesIntersect and
    // surfacesClose; each expression below is theirs, in their order (see the file head).
    //
    // The neighbours that interact (touching, or close enough to attract) are gathered
    // into a batch, across atoms, in the order of the neighbour lists. Each stage of the law
    // then runs over the whole batch: the contacts are independent, so the processor works
    // on several at once, where one contact's chain of square roots and divisions would
    // otherwise stall it. The forces are added in the batch's order, which is the stock
    // loop's, so that every sum is the same sum.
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

      Atom * const atom = lmp_->atom;
      Pass pass;
      // LAMMPS' per-atom vectors are contiguous (memory->create): the j atom's row is read
      // from the first row's address, not through the array of row pointers, which would
      // cost a cache line of its own per neighbour and vector
      pass.x = atom->x[0];
      pass.v = atom->v[0];
      pass.f = atom->f[0];
      pass.omega = atom->omega[0];
      pass.torque = atom->torque[0];
      pass.radius = atom->radius;
      pass.rmass = atom->rmass;
      pass.type = atom->type;
      pass.mask = atom->mask;
      pass.nlocal = atom->nlocal;
      pass.newton_pair = lmp_->force->newton_pair;
      pass.freeze_group_bit = pg->freeze_group_bit();
      pass.computeflag = pg->computeflag();
      pass.update_history = pass.computeflag && pg->shearupdate();
      pass.evflag = pg->evflag;
      pass.dt = lmp_->update->dt;
      // the registry holds the properties of the types in use, as the cohesion model reads them
      pass.stride = lmp_->force->registry.max_type() + 1;
      pass.pg = pg;

      // per type pair, as the stock models read them (k / nktv2p: the same division)
      const double nktv2p = lmp_->force->nktv2p;
      coefficients_.resize(pass.stride * pass.stride);
      for (int it = 1; it < pass.stride; it++)
        for (int jt = 1; jt < pass.stride; jt++)
        {
          PairCoefficients & c = coefficients_[it * pass.stride + jt];
          c.kn = k_n[it][jt] / nktv2p;
          c.kt = k_t[it][jt] / nktv2p;
          c.gamman = gamma_n[it][jt];
          c.gammat = gamma_t[it][jt];
          c.mu = coeffFrict[it][jt];
          c.cohesive = cohesion_.acts(it, jt);
        }
      pass.coefficients = coefficients_.data();

      const double contactDistanceMultiplier =
          lmp_->neighbor->contactDistanceFactor * lmp_->neighbor->contactDistanceFactor;
      const int dnum = pg->dnum();
      const double * const x = pass.x;
      const double * const radius = pass.radius;
      Batch & batch = batch_;
      batch.n = batch.touching.n = batch.close.n = 0;

      for (int ii = 0; ii < inum; ii++)
      {
        const int i = ilist[ii];
        const double xtmp = x[3 * i];
        const double ytmp = x[3 * i + 1];
        const double ztmp = x[3 * i + 2];
        const double radi = radius[i];
        int * const contact_flags = first_contact_flag[i];
        double * const all_contact_hist = first_contact_hist[i];
        const int * const jlist = firstneigh[i];
        const int jnum = numneigh[i];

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

          Pairs & s = touching ? batch.touching : batch.close;
          const int k = s.n++;
          batch.order[batch.n++] = touching ? k : -1 - k;
          s.i[k] = i;
          s.j[k] = j;
          s.flags[k] = &contact_flags[jj];
          s.shear[k] = &all_contact_hist[dnum * jj + shearOffset_];
          s.dx[k] = delx;
          s.dy[k] = dely;
          s.dz[k] = delz;
          s.rsq[k] = rsq;
          s.radi[k] = radi;
          s.radj[k] = radj;
          if (batch.n == Batch::capacity) flush(pass);
        }
      }
      flush(pass);
    }

    // What a pass over the neighbour lists reads, once per call.
    struct Pass {
      const double * x;
      const double * v;
      double * f;
      const double * omega;
      double * torque;
      const double * radius;
      const double * rmass;
      const int * type;
      const int * mask;
      int nlocal, newton_pair, freeze_group_bit, stride;
      bool computeflag, update_history, evflag;
      double dt;
      const struct PairCoefficients * coefficients;
      PairGran * pg;
    };

    // Interacting neighbours of one kind (touching, or close), one array per quantity so
    // that each stage of the law is a loop the compiler can run two or four at a time.
    struct Pairs {
      static const int capacity = 64;
      int n;
      int i[capacity], j[capacity];
      int * flags[capacity];
      double * shear[capacity];
      double dx[capacity], dy[capacity], dz[capacity], rsq[capacity], radi[capacity], radj[capacity];
      // the results: the force on i (j has its negative) and, touching, both torques
      double Fx[capacity], Fy[capacity], Fz[capacity];
      double Tix[capacity], Tiy[capacity], Tiz[capacity], Tjx[capacity], Tjy[capacity], Tjz[capacity];
      bool acts[capacity];
    };

    // The law's inputs and intermediates of the touching pairs, gathered from the atoms.
    struct Contacts {
      static const int capacity = Pairs::capacity;
      double mi[capacity], mj[capacity];
      bool freezei[capacity], freezej[capacity], cohesive[capacity];
      double kn[capacity], kt[capacity], gamman[capacity], gammat[capacity], mu[capacity];
      double vrx[capacity], vry[capacity], vrz[capacity];
      double wix[capacity], wiy[capacity], wiz[capacity], wjx[capacity], wjy[capacity], wjz[capacity];
      double sx[capacity], sy[capacity], sz[capacity];  // the shear history
      double enx[capacity], eny[capacity], enz[capacity], cri[capacity], crj[capacity], meff[capacity];
      double vtr1[capacity], vtr2[capacity], vtr3[capacity], frictionFn[capacity];
      int itype[capacity], jtype[capacity];
    };

    struct Batch {
      static const int capacity = Pairs::capacity;
      int n;
      int order[capacity];  // k >= 0: touching[k]; k < 0: close[-1 - k]
      Pairs touching, close;
      Contacts contacts;
    };

    void flush(const Pass & p)
    {
      Batch & b = batch_;
      touchingLaw(p, b.touching, b.contacts);
      closeLaw(p, b.close);

      // the forces, in the lists' order; j's force is -F exactly (the stock sums the same
      // terms negated, and rounding is symmetric in sign)
      for (int m = 0; m < b.n; m++)
      {
        const bool touching = b.order[m] >= 0;
        const Pairs & s = touching ? b.touching : b.close;
        const int k = touching ? b.order[m] : -1 - b.order[m];
        if (!s.acts[k]) continue;
        const int i = s.i[k], j = s.j[k];
        const double F[3] = { s.Fx[k], s.Fy[k], s.Fz[k] };
        if (p.computeflag)
        {
          const double relax_i = p.pg->relax(i);
          for (int c = 0; c < 3; c++) p.f[3 * i + c] += relax_i * F[c];
          if (touching)
          {
            p.torque[3 * i] += relax_i * s.Tix[k];
            p.torque[3 * i + 1] += relax_i * s.Tiy[k];
            p.torque[3 * i + 2] += relax_i * s.Tiz[k];
          }
          if (p.newton_pair || j < p.nlocal)
          {
            const double relax_j = p.pg->relax(j);
            for (int c = 0; c < 3; c++) p.f[3 * j + c] += relax_j * -F[c];
            if (touching)
            {
              p.torque[3 * j] += relax_j * s.Tjx[k];
              p.torque[3 * j + 1] += relax_j * s.Tjy[k];
              p.torque[3 * j + 2] += relax_j * s.Tjz[k];
            }
          }
        }
        if (p.evflag)
          p.pg->ev_tally_xyz(i, j, p.nlocal, p.newton_pair, 0.0, 0.0, F[0], F[1], F[2], s.dx[k], s.dy[k], s.dz[k]);
      }
      b.n = b.touching.n = b.close.n = 0;
    }

    // surface model default, normal model hooke/stiffness, cohesion vdw and tangential
    // model history, for the touching pairs
    void touchingLaw(const Pass & p, Pairs & s, Contacts & c)
    {
      const int n = s.n;
      for (int k = 0; k < n; k++)  // gather
      {
        const int i = s.i[k], j = s.j[k];
        c.mi[k] = p.rmass[i];
        c.mj[k] = p.rmass[j];
        c.freezei[k] = p.mask[i] & p.freeze_group_bit;
        c.freezej[k] = p.mask[j] & p.freeze_group_bit;
        c.itype[k] = p.type[i];
        c.jtype[k] = p.type[j];
        const PairCoefficients & pc = p.coefficients[c.itype[k] * p.stride + c.jtype[k]];
        c.kn[k] = pc.kn;
        c.kt[k] = pc.kt;
        c.gamman[k] = pc.gamman;
        c.gammat[k] = pc.gammat;
        c.mu[k] = pc.mu;
        c.cohesive[k] = pc.cohesive;
        c.vrx[k] = p.v[3 * i] - p.v[3 * j];
        c.vry[k] = p.v[3 * i + 1] - p.v[3 * j + 1];
        c.vrz[k] = p.v[3 * i + 2] - p.v[3 * j + 2];
        c.wix[k] = p.omega[3 * i];
        c.wiy[k] = p.omega[3 * i + 1];
        c.wiz[k] = p.omega[3 * i + 2];
        c.wjx[k] = p.omega[3 * j];
        c.wjy[k] = p.omega[3 * j + 1];
        c.wjz[k] = p.omega[3 * j + 2];
        c.sx[k] = s.shear[k][0];
        c.sy[k] = s.shear[k][1];
        c.sz[k] = s.shear[k][2];
        *s.flags[k] |= CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL;
        s.acts[k] = true;
      }

      // the normal, the overlap, the relative velocity at the contact point, and the
      // spring and dashpot
      for (int k = 0; k < n; k++)
      {
        const double r = sqrt(s.rsq[k]);
        const double rinv = 1.0 / r;
        const double enx = s.dx[k] * rinv;
        const double eny = s.dy[k] * rinv;
        const double enz = s.dz[k] * rinv;
        const double meffBoth = c.mi[k] * c.mj[k] / (c.mi[k] + c.mj[k]);
        const double meff = c.freezej[k] ? c.mi[k] : (c.freezei[k] ? c.mj[k] : meffBoth);
        const double deltan = (s.radi[k] + s.radj[k]) - r;
        const double cri = s.radi[k] - 0.5 * deltan;
        const double crj = s.radj[k] - 0.5 * deltan;
        const double vn = c.vrx[k] * enx + c.vry[k] * eny + c.vrz[k] * enz;
        const double vt1 = c.vrx[k] - vn * enx;
        const double vt2 = c.vry[k] - vn * eny;
        const double vt3 = c.vrz[k] - vn * enz;
        const double wr1 = (cri * c.wix[k] + crj * c.wjx[k]) * rinv;
        const double wr2 = (cri * c.wiy[k] + crj * c.wjy[k]) * rinv;
        const double wr3 = (cri * c.wiz[k] + crj * c.wjz[k]) * rinv;
        c.vtr1[k] = vt1 - (s.dz[k] * wr2 - s.dy[k] * wr3);
        c.vtr2[k] = vt2 - (s.dx[k] * wr3 - s.dz[k] * wr1);
        c.vtr3[k] = vt3 - (s.dy[k] * wr1 - s.dx[k] * wr2);
        const double Fn = -(meff * c.gamman[k]) * vn + c.kn[k] * deltan;
        s.Fx[k] = Fn * enx;
        s.Fy[k] = Fn * eny;
        s.Fz[k] = Fn * enz;
        c.frictionFn[k] = Fn;
        c.enx[k] = enx;
        c.eny[k] = eny;
        c.enz[k] = enz;
        c.cri[k] = cri;
        c.crj[k] = crj;
        c.meff[k] = meff;
      }

      // the capped attraction, and the normal force friction takes
      ContactModels::SurfacesCloseData pair;  // the fields the cohesion model reads
      for (int k = 0; k < n; k++)
      {
        if (!c.cohesive[k]) continue;
        fillPair(pair, s, k, c.itype[k], c.jtype[k]);
        const double Fvdw = cohesion_.touchingForce(pair);
        if (Fvdw == 0.0) continue;
        c.frictionFn[k] = cohesion_.frictionNormalForce(c.frictionFn[k], Fvdw);
        *s.flags[k] |= CONTACT_COHESION_MODEL;
        const double scale = -Fvdw;
        s.Fx[k] += scale * c.enx[k];
        s.Fy[k] += scale * c.eny[k];
        s.Fz[k] += scale * c.enz[k];
      }

      // the shear spring, its Coulomb limit and dashpot; both outcomes of the limit are
      // computed and one is kept, so that the loop has no branch
      const bool update_history = p.update_history;
      const double dt = p.dt;
      for (int k = 0; k < n; k++)
      {
        const double enx = c.enx[k], eny = c.eny[k], enz = c.enz[k];
        const double vtr1 = c.vtr1[k], vtr2 = c.vtr2[k], vtr3 = c.vtr3[k];
        double sh1 = c.sx[k], sh2 = c.sy[k], sh3 = c.sz[k];
        if (update_history)
        {
          sh1 += vtr1 * dt;
          sh2 += vtr2 * dt;
          sh3 += vtr3 * dt;
          const double rsht = sh1 * enx + sh2 * eny + sh3 * enz;
          sh1 -= rsht * enx;
          sh2 -= rsht * eny;
          sh3 -= rsht * enz;
        }
        const double kt = c.kt[k];
        const double shrmag = sqrt(sh1 * sh1 + sh2 * sh2 + sh3 * sh3);
        const double Fe1 = -(kt * sh1);
        const double Fe2 = -(kt * sh2);
        const double Fe3 = -(kt * sh3);
        const double Ft_shear = kt * shrmag;
        const double Ft_friction = c.mu[k] * fabs(c.frictionFn[k]);
        const bool slides = Ft_shear > Ft_friction;
        const bool noShear = shrmag == 0.0;
        // sliding: the spring force scaled to the limit, the spring reset to it
        const double ratio = Ft_friction / Ft_shear;
        const double Fs1 = noShear ? 0.0 : Fe1 * ratio;
        const double Fs2 = noShear ? 0.0 : Fe2 * ratio;
        const double Fs3 = noShear ? 0.0 : Fe3 * ratio;
        // sticking: the spring and the dashpot
        const double gammat = c.meff[k] * c.gammat[k];
        const double Ft1 = slides ? Fs1 : Fe1 - gammat * vtr1;
        const double Ft2 = slides ? Fs2 : Fe2 - gammat * vtr2;
        const double Ft3 = slides ? Fs3 : Fe3 - gammat * vtr3;
        const bool resets = update_history && slides && !noShear;
        c.sx[k] = resets ? -Ft1 / kt : sh1;
        c.sy[k] = resets ? -Ft2 / kt : sh2;
        c.sz[k] = resets ? -Ft3 / kt : sh3;
        const double tor1 = eny * Ft3 - enz * Ft2;
        const double tor2 = enz * Ft1 - enx * Ft3;
        const double tor3 = enx * Ft2 - eny * Ft1;
        const double cri = c.cri[k], crj = c.crj[k];
        s.Tix[k] = -cri * tor1;
        s.Tiy[k] = -cri * tor2;
        s.Tiz[k] = -cri * tor3;
        s.Tjx[k] = -crj * tor1;
        s.Tjy[k] = -crj * tor2;
        s.Tjz[k] = -crj * tor3;
        s.Fx[k] += Ft1;
        s.Fy[k] += Ft2;
        s.Fz[k] += Ft3;
      }
      for (int k = 0; k < n; k++)  // scatter
      {
        s.shear[k][0] = c.sx[k];
        s.shear[k][1] = c.sy[k];
        s.shear[k][2] = c.sz[k];
      }
    }

    // surfacesClose, for the pairs within the contact distance but not touching: the
    // normal model marks the pair, the cohesion model pulls across the gap, the
    // tangential model forgets the shear
    void closeLaw(const Pass & p, Pairs & s)
    {
      ContactModels::SurfacesCloseData pair;
      for (int k = 0; k < s.n; k++)
      {
        int & flags = *s.flags[k];
        flags |= CONTACT_NORMAL_MODEL;
        s.acts[k] = false;
        const int itype = p.type[s.i[k]], jtype = p.type[s.j[k]];
        if (p.coefficients[itype * p.stride + jtype].cohesive)
        {
          fillPair(pair, s, k, itype, jtype);
          const double r = sqrt(s.rsq[k]);
          const double Fvdw = cohesion_.gapForce(pair, r - (s.radi[k] + s.radj[k]));
          if (Fvdw == 0.0)
            flags &= ~CONTACT_COHESION_MODEL;
          else
          {
            const double rinv = 1.0 / r;
            const double scale = -Fvdw;
            s.Fx[k] = scale * (s.dx[k] * rinv);
            s.Fy[k] = scale * (s.dy[k] * rinv);
            s.Fz[k] = scale * (s.dz[k] * rinv);
            flags |= CONTACT_COHESION_MODEL;
            s.acts[k] = true;
          }
        }
        flags &= ~CONTACT_TANGENTIAL_MODEL;
        s.shear[k][0] = 0.0;
        s.shear[k][1] = 0.0;
        s.shear[k][2] = 0.0;
      }
    }

    static inline void fillPair(ContactModels::SurfacesCloseData & pair, const Pairs & s, int k, int itype, int jtype)
    {
      pair.i = s.i[k];
      pair.j = s.j[k];
      pair.itype = itype;
      pair.jtype = jtype;
      pair.radi = s.radi[k];
      pair.radj = s.radj[k];
      pair.radsum = s.radi[k] + s.radj[k];
    }

    LAMMPS * const lmp_;  // Granular keeps its Pointers private
    NoHistory noHistory_;
    NormalOptions normalOptions_;
    TangentialOptions tangentialOptions_;
    ContactModels::CohesionModel<ContactModels::COHESION_VDW> cohesion_;  // the law's own instance
    int shearOffset_;
    bool fused_;        // contact_path fused
    std::string why_;   // a setting the fused loop does not evaluate, or empty
    bool reported_;
    double ** k_n;      // the registry's matrices, as the stock models read them
    double ** k_t;
    double ** gamma_n;
    double ** gamma_t;
    double ** coeffFrict;
    std::vector<PairCoefficients> coefficients_;  // [itype * (max_type + 1) + jtype]
    Batch batch_;
  };

  template<>
  struct PairStyleFor<HookeHistoryVdwModel> { typedef FusedHookeHistoryVdw type; };

}

}

#endif // PAIR_GRAN_FUSED_H_
