/* ----------------------------------------------------------------------
    subdomain_cuts -- see subdomain_cuts.h.
    Part of the CFD-DEM van der Waals suite; GPL-3.0-or-later, as LIGGGHTS.
------------------------------------------------------------------------- */

#include "subdomain_cuts.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "irregular.h"
#include "modify.h"
#include "fix_mesh.h"
#include "fix_read_restart.h"
#include "memory.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

SubdomainCuts::SubdomainCuts(LAMMPS * lmp) : Pointers(lmp) {}

void SubdomainCuts::migrateAtoms()
{
  // Right after read_restart the atoms' restart data of the fixes still to be defined
  // (contact histories, the coupling's fluid forces) lies in atom->extra, which
  // Irregular does not carry: a temporary fix READ_RESTART carries it, as read_restart
  // itself does when it migrates atoms.
  const int nextra = atom->nextra_store;
  if (nextra) {
    char cextra[16], cfix[16];
    std::snprintf(cextra, sizeof cextra, "%d", nextra);
    std::snprintf(cfix, sizeof cfix, "%d", modify->nfix_restart_peratom);
    char * args[5] = { (char *) "_subdomain_cuts", (char *) "all", (char *) "READ_RESTART",
                       cextra, cfix };
    modify->add_fix(5, args);
  }
  if (atom->map_style) atom->map_init();
  Irregular * irregular = new Irregular(lmp);
  irregular->migrate_atoms();
  delete irregular;
  if (nextra) {
    memory->destroy(atom->extra);
    memory->create(atom->extra, atom->nmax, nextra, "atom:extra");
    FixReadRestart * fix =
      static_cast<FixReadRestart *>(modify->fix[modify->find_fix("_subdomain_cuts")]);
    for (int i = 0; i < atom->nlocal; i++)
      for (int j = 0; j < fix->count[i]; j++)
        atom->extra[i][j] = fix->extra[i][j];
    modify->delete_fix("_subdomain_cuts");
  }
}

void SubdomainCuts::command(int narg, char ** arg)
{
  if (!domain->box_exist)
    error->all(FLERR, "subdomain_cuts: no box yet (after create_box or read_restart)");
  if (domain->triclinic)
    error->all(FLERR, "subdomain_cuts: a triclinic box is not supported");
  for (int i = 0; i < modify->nfix; i++)
    if (dynamic_cast<FixMesh *>(modify->fix[i]))
      error->all(FLERR, "subdomain_cuts: must come before any fix mesh (its elements are "
                        "assigned to the subdomains when it is created)");

  double * splits[3] = { comm->xsplit, comm->ysplit, comm->zsplit };
  const char * names = "xyz";
  bool given[3] = { false, false, false };
  bool anyCut = false;
  int iarg = 0;
  while (iarg < narg) {
    const char * dim = std::strchr(names, arg[iarg][0]);
    if (!dim || arg[iarg][1] != '\0') {
      std::string msg = std::string("subdomain_cuts: '") + arg[iarg] + "' is not x, y or z";
      error->all(FLERR, msg.c_str());
    }
    const int d = dim - names;
    if (given[d]) {
      std::string msg = std::string("subdomain_cuts: ") + names[d] + " is given twice";
      error->all(FLERR, msg.c_str());
    }
    given[d] = true;
    iarg++;
    // the P - 1 cuts of this dimension: every argument up to the next dimension's name
    std::vector<double> cuts;
    while (iarg < narg && !std::strchr(names, arg[iarg][0])) {
      char * end = NULL;
      const double c = std::strtod(arg[iarg], &end);
      if (end == arg[iarg] || *end != '\0') {
        std::string msg = std::string("subdomain_cuts: '") + arg[iarg] +
                          "' is neither a cut (a number) nor x, y or z";
        error->all(FLERR, msg.c_str());
      }
      cuts.push_back(c);
      iarg++;
    }
    const int P = comm->procgrid[d];
    char msg[512];
    if (cuts.empty()) continue;  // named without cuts: equal slabs, as not named
    if (static_cast<int>(cuts.size()) != P - 1) {
      std::snprintf(msg, sizeof msg, "subdomain_cuts: %c has %d cut(s); the processor grid "
                    "has %d subdomain(s) in %c, so it needs %d", names[d], int(cuts.size()), P,
                    names[d], P - 1);
      error->all(FLERR, msg);
    }
    const double lo = domain->boxlo[d], prd = domain->prd[d];
    double previous = lo;
    for (int k = 0; k < P - 1; k++) {
      if (!(cuts[k] > previous) || !(cuts[k] < lo + prd)) {
        std::snprintf(msg, sizeof msg, "subdomain_cuts: the %c cuts must increase strictly "
                      "inside the box (%g, %g); cut %d is %g", names[d], lo, lo + prd, k + 1,
                      cuts[k]);
        error->all(FLERR, msg);
      }
      splits[d][k + 1] = (cuts[k] - lo) / prd;
      previous = cuts[k];
    }
    anyCut = true;
  }
  if (!anyCut) return;

  // Comm::setup() then finds the ghost ranges of unequal subdomains (updown), Irregular
  // the owner of an atom by a binary search of the splits
  comm->uniform = 0;
  domain->set_local_box();

  const bigint before = atom->natoms;
  domain->reset_box();
  migrateAtoms();

  bigint nlocal = atom->nlocal, natoms = 0;
  MPI_Allreduce(&nlocal, &natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (natoms != before) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "subdomain_cuts: lost atoms moving them to their "
                  "subdomains: " BIGINT_FORMAT " of " BIGINT_FORMAT, before - natoms, before);
    error->all(FLERR, msg);
  }
  // The bounds printed are the subdomains' own, gathered from every rank after the move, not
  // the splits asked for: a box never applied shows as the uniform one
  double box[6] = {domain->sublo[0], domain->sublo[1], domain->sublo[2],
                   domain->subhi[0], domain->subhi[1], domain->subhi[2]};
  std::vector<double> boxes(comm->me == 0 ? 6 * comm->nprocs : 0);
  MPI_Gather(box, 6, MPI_DOUBLE, boxes.data(), 6, MPI_DOUBLE, 0, world);
  if (comm->me == 0) {
    for (int d = 0; d < 3; d++) {
      if (comm->procgrid[d] == 1) continue;
      std::vector<double> bounds;
      for (int p = 0; p < comm->nprocs; p++) {
        bounds.push_back(boxes[6 * p + d]);
        bounds.push_back(boxes[6 * p + 3 + d]);
      }
      std::sort(bounds.begin(), bounds.end());
      bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
      std::string line = std::string("  subdomains in ") + names[d] + ":";
      for (const double v : bounds) {
        char text[32];
        std::snprintf(text, sizeof text, " %.9g", v);
        line += text;
      }
      if (screen) fprintf(screen, "%s\n", line.c_str());
      if (logfile) fprintf(logfile, "%s\n", line.c_str());
    }
  }
}
