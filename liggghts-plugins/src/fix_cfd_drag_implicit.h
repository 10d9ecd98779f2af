/* ----------------------------------------------------------------------
    fix cfd/drag/implicit: the fluid forces of the CFD-DEM coupling, applied
    at every DEM step (DESIGN: "implicit drag: Ksl (u_f - v) re-evaluated with
    the particle's current v each DEM step").

    Part of the CFD-DEM van der Waals suite; GPL-3.0-or-later, as LIGGGHTS.

    Syntax:  fix ID group cfd/drag/implicit

    Creates four per-atom properties (fix property/atom, they move with the
    atoms between processors) that the coupling writes each coupling interval:
        Ksl        scalar  implicit drag coefficient K (N s/m)
        uf         vector  fluid velocity at the particle (m/s)
        fExplicit  vector  explicit drag (explicit momentum coupling) (N)
        fStress    vector  force of the gas stress field on the particle,
                           -V_p grad p, which in model A the gas
                           does not lose as interphase momentum (N)
    and applies f += Ksl (uf - v) + fExplicit + fStress each step, with v
    current. It also sums, per atom, the drag impulse it gave since the
    coupling last reset it
        fluidImpulse  vector  sum of (Ksl (uf - v) + fExplicit) dt  (N s)
    so that the gas can take exactly the momentum the particles received
    (SPEC section 4: what the gas loses equals what the particles gain).

    Global vector (3): the total fluid force on the group at the last step.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(cfd/drag/implicit,FixCfdDragImplicit)

#else

#ifndef LMP_FIX_CFD_DRAG_IMPLICIT_H
#define LMP_FIX_CFD_DRAG_IMPLICIT_H

#include "fix.h"

namespace LAMMPS_NS {

class FixCfdDragImplicit : public Fix {
 public:
  FixCfdDragImplicit(class LAMMPS *, int, char **);
  void post_create();
  void pre_delete(bool unfixflag);
  int setmask();
  void setup(int);
  void post_force(int);
  double compute_vector(int);

  // Per-atom arrays for the coupling (indexed by local atom, valid until the next run)
  double * Ksl();
  double ** uf();
  double ** fExplicit();
  double ** fStress();
  double ** fluidImpulse();

 private:
  class FixPropertyAtom * addProperty(const char * name, bool isVector);
  void apply(bool countImpulse);

  class FixPropertyAtom * fixKsl_;
  class FixPropertyAtom * fixUf_;
  class FixPropertyAtom * fixExplicit_;
  class FixPropertyAtom * fixStress_;
  class FixPropertyAtom * fixImpulse_;
  double total_[3];
};

}

#endif
#endif
