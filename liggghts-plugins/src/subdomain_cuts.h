/* ----------------------------------------------------------------------
    subdomain_cuts -- the planes at which the processor grid cuts the box.
    Part of the CFD-DEM van der Waals suite; GPL-3.0-or-later, as LIGGGHTS.

    subdomain_cuts [x c1 ... c(Px-1)] [y ...] [z c1 ... c(Pz-1)]

    `processors Px Py Pz` cuts the box into equal slabs. A coupled run wants the DEM's
    subdomains to be the gas decomposition's (each rank's particles in its own cells) and
    unequal bands in height (the dense bed against a near-empty freeboard), which needs
    cuts at given cell faces. LIGGGHTS-PUBLIC has no `balance` command; its Comm, Domain
    and Irregular keep LAMMPS' non-uniform splits (comm->xsplit, ...), which this command
    sets. The cuts are positions in box units, increasing, strictly inside the box; a
    dimension named without cuts, or not named, keeps its equal slabs. The atoms then move
    to their new owners, with their restart data when the command follows read_restart.
    Primitive walls only: a fix mesh's elements are assigned to subdomains when the fix
    is created, so the command stops if one exists.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS

CommandStyle(subdomain_cuts,SubdomainCuts)

#else

#ifndef LMP_SUBDOMAIN_CUTS_H
#define LMP_SUBDOMAIN_CUTS_H

#include "pointers.h"

namespace LAMMPS_NS {

class SubdomainCuts : protected Pointers {
 public:
  SubdomainCuts(class LAMMPS *);
  void command(int, char **);
 private:
  void migrateAtoms();
};

}

#endif
#endif
