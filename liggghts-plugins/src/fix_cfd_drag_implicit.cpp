/* ----------------------------------------------------------------------
    fix cfd/drag/implicit -- see fix_cfd_drag_implicit.h.
    Part of the CFD-DEM van der Waals suite; GPL-3.0-or-later, as LIGGGHTS.
------------------------------------------------------------------------- */

#include "fix_cfd_drag_implicit.h"

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "update.h"

#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

FixCfdDragImplicit::FixCfdDragImplicit(LAMMPS * lmp, int narg, char ** arg) :
  Fix(lmp, narg, arg),
  fixKsl_(NULL),
  fixUf_(NULL),
  fixExplicit_(NULL),
  fixStress_(NULL),
  fixImpulse_(NULL)
{
  if (narg != 3) error->fix_error(FLERR, this, "takes no arguments: fix ID group cfd/drag/implicit");
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  total_[0] = total_[1] = total_[2] = 0.0;
}

FixPropertyAtom * FixCfdDragImplicit::addProperty(const char * name, bool isVector)
{
  // fix <name> all property/atom <name> scalar|vector restart=yes ghost=no reverse=no 0 [0 0]
  const char * args[11] = { name, "all", "property/atom", name, isVector ? "vector" : "scalar",
                            "yes", "no", "no", "0.", "0.", "0." };
  return modify->add_fix_property_atom(isVector ? 11 : 9, const_cast<char **>(args), style);
}

void FixCfdDragImplicit::post_create()
{
  fixKsl_ = addProperty("Ksl", false);
  fixUf_ = addProperty("uf", true);
  fixExplicit_ = addProperty("fExplicit", true);
  fixStress_ = addProperty("fStress", true);
  fixImpulse_ = addProperty("fluidImpulse", true);
}

void FixCfdDragImplicit::pre_delete(bool unfixflag)
{
  if (!unfixflag) return;
  const char * names[5] = { "Ksl", "uf", "fExplicit", "fStress", "fluidImpulse" };
  for (int k = 0; k < 5; k++)
    if (modify->find_fix(names[k]) >= 0) modify->delete_fix(names[k]);
}

int FixCfdDragImplicit::setmask()
{
  return POST_FORCE;
}

// Forces are recomputed at setup; the fluid force is applied again, but its impulse was
// already counted at the step that first computed it.
void FixCfdDragImplicit::setup(int)
{
  apply(false);
}

void FixCfdDragImplicit::post_force(int)
{
  apply(true);
}

void FixCfdDragImplicit::apply(bool countImpulse)
{
  double ** const v = atom->v;
  double ** const f = atom->f;
  const int * const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double * const Ksl = fixKsl_->vector_atom;
  double ** const uf = fixUf_->array_atom;
  double ** const fExplicit = fixExplicit_->array_atom;
  double ** const fStress = fixStress_->array_atom;
  double ** const impulse = fixImpulse_->array_atom;
  const double dt = update->dt;

  total_[0] = total_[1] = total_[2] = 0.0;
  for (int i = 0; i < nlocal; i++)
  {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++)
    {
      const double drag = Ksl[i] * (uf[i][k] - v[i][k]) + fExplicit[i][k];
      f[i][k] += drag + fStress[i][k];
      if (countImpulse) impulse[i][k] += drag * dt;
      total_[k] += drag + fStress[i][k];
    }
  }
}

double FixCfdDragImplicit::compute_vector(int n)
{
  double all = 0.0;
  MPI_Allreduce(&total_[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double * FixCfdDragImplicit::Ksl() { return fixKsl_->vector_atom; }
double ** FixCfdDragImplicit::uf() { return fixUf_->array_atom; }
double ** FixCfdDragImplicit::fExplicit() { return fixExplicit_->array_atom; }
double ** FixCfdDragImplicit::fStress() { return fixStress_->array_atom; }
double ** FixCfdDragImplicit::fluidImpulse() { return fixImpulse_->array_atom; }
