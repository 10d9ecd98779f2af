// DemEngine on LIGGGHTS 3.8 (see demEngine.h). The one file of the suite that includes
// LIGGGHTS headers next to the coupling.
#include "cfddem/demEngine.h"

#include "atom.h"
#include "fix.h"
#include "fix_cfd_drag_implicit.h"
#include "fix_property_global.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

namespace cfddem {

using LAMMPS_NS::FixCfdDragImplicit;

struct DemEngine::Impl
{
    std::string script;
    MPI_Comm comm;
    LAMMPS_NS::LAMMPS* lmp = nullptr;
    FixCfdDragImplicit* fluid = nullptr;
    bool ranOnce = false;
};

namespace {

// LIGGGHTS resolves an input's relative paths (meshes, restarts, includes) against the
// process's working directory; the solver runs in the case folder, the script lives in DEM/.
struct WorkingDirectory
{
    explicit WorkingDirectory(const std::string& dir)
    {
        char buf[4096];
        if (!getcwd(buf, sizeof buf)) throw std::runtime_error("cannot read the working directory");
        previous = buf;
        if (!dir.empty() && chdir(dir.c_str()) != 0)
            throw DemInputError("cannot enter the DEM folder " + dir);
    }
    ~WorkingDirectory() { if (chdir(previous.c_str()) != 0) {} }
    std::string previous;
};

std::string directoryOf(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

std::string baseName(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string absolute(const std::string& path)
{
    if (!path.empty() && path[0] == '/') return path;
    char buf[4096];
    if (!getcwd(buf, sizeof buf)) throw std::runtime_error("cannot read the working directory");
    return std::string(buf) + "/" + path;
}

} // namespace

DemEngine::DemEngine(MPI_Comm comm, const std::string& inputScript, const std::string& logFile, bool echoScreen,
                     const std::string& restartFile)
    : impl_(new Impl)
{
    impl_->script = inputScript;
    impl_->comm = comm;
    const std::string log = absolute(logFile);
    {
        FILE* probe = std::fopen(inputScript.c_str(), "r");
        if (!probe) throw DemInputError("cannot open the DEM input " + inputScript);
        std::fclose(probe);
    }
    std::vector<std::string> args = {"liggghts", "-log", log, "-echo", "none"};
    if (!echoScreen) { args.push_back("-screen"); args.push_back("none"); }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(&a[0]);
    argv.push_back(nullptr);

    WorkingDirectory inDem(directoryOf(inputScript));
    impl_->lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), argv.data(), comm);
    if (!restartFile.empty())
        impl_->lmp->input->one(("variable restartFile index " + absolute(restartFile)).c_str());
    impl_->lmp->input->file(baseName(inputScript).c_str());

    if (impl_->lmp->update->dt <= 0.0)
        throw DemInputError(inputScript + ": timestep is " + std::to_string(impl_->lmp->update->dt) + "; it must be > 0");
    auto* modify = impl_->lmp->modify;
    LAMMPS_NS::Fix* fluid = modify->find_fix_style("cfd/drag/implicit", 0);
    if (!fluid)
    {
        // The coupling's forces need the fix; add it rather than ask every input for it.
        impl_->lmp->input->one("fix cfdCouplingForces all cfd/drag/implicit");
        fluid = modify->find_fix_style("cfd/drag/implicit", 0);
    }
    impl_->fluid = static_cast<FixCfdDragImplicit*>(fluid);
    // Set up the atoms' per-atom properties (and neighbour lists) before the first exchange.
    impl_->lmp->input->one("run 0");
    impl_->ranOnce = true;
}

DemEngine::~DemEngine()
{
    WorkingDirectory inDem(directoryOf(impl_->script));
    delete impl_->lmp;
}

const std::string& DemEngine::inputScript() const { return impl_->script; }
double DemEngine::timestep() const { return impl_->lmp->update->dt; }

double DemEngine::contactTime() const
{
    auto* lmp = impl_->lmp;
    auto* kn = static_cast<LAMMPS_NS::FixPropertyGlobal*>(
        lmp->modify->find_fix_property("kn", "property/global", "peratomtypepair", 0, 0, "cfd coupling", false));
    if (!kn)
        throw DemInputError(impl_->script + ": no `fix property/global kn peratomtypepair` (a linear spring, "
                            "model hooke/stiffness); the coupling checks the DEM time step against the "
                            "contact time pi sqrt(m_eff/k_n) and cannot estimate it without k_n");
    double knMax = 0.0;
    const int ntypes = lmp->atom->ntypes;
    for (int i = 1; i <= ntypes; i++)
        for (int j = 1; j <= ntypes; j++)
            knMax = std::max(knMax, kn->compute_array(i - 1, j - 1));
    double mMin = DBL_MAX;
    for (int i = 0; i < lmp->atom->nlocal; i++) mMin = std::min(mMin, lmp->atom->rmass[i]);
    double mAll = DBL_MAX;
    MPI_Allreduce(&mMin, &mAll, 1, MPI_DOUBLE, MPI_MIN, impl_->comm);
    if (mAll == DBL_MAX || knMax <= 0.0) return DBL_MAX;  // no particles or no springs yet
    return M_PI * std::sqrt(0.5 * mAll / knMax);
}

void DemEngine::run(long long n)
{
    if (n <= 0) return;
    WorkingDirectory inDem(directoryOf(impl_->script));
    // "pre no": neighbour lists and forces carry over from the previous run, as in CFDEM.
    const std::string cmd = "run " + std::to_string(n) + (impl_->ranOnce ? " pre no post no" : " post no");
    impl_->lmp->input->one(cmd.c_str());
    impl_->ranOnce = true;
}

void DemEngine::command(const std::string& line)
{
    WorkingDirectory inDem(directoryOf(impl_->script));
    // "include <file>" through one() would only open the file (LAMMPS reads it in its
    // file() loop): run the file's lines here instead
    std::istringstream words(line);
    std::string first, file, rest;
    words >> first >> file;
    if (first == "include" && !file.empty() && !(words >> rest))
        impl_->lmp->input->file(file.c_str());
    else
        impl_->lmp->input->one(line.c_str());
    impl_->ranOnce = false;
}

void DemEngine::writeRestart(const std::string& file)
{
    impl_->lmp->input->one(("write_restart " + absolute(file)).c_str());
    impl_->ranOnce = false;
}

long long DemEngine::step() const { return static_cast<long long>(impl_->lmp->update->ntimestep); }

int DemEngine::nLocal() const { return impl_->lmp->atom->nlocal; }

long long DemEngine::nGlobal() const { return static_cast<long long>(impl_->lmp->atom->natoms); }

const double* DemEngine::position(int i) const { return impl_->lmp->atom->x[i]; }
const double* DemEngine::velocity(int i) const { return impl_->lmp->atom->v[i]; }
double DemEngine::radius(int i) const { return impl_->lmp->atom->radius[i]; }
double DemEngine::mass(int i) const { return impl_->lmp->atom->rmass[i]; }
long long DemEngine::id(int i) const { return static_cast<long long>(impl_->lmp->atom->tag[i]); }

void DemEngine::setFluidForce(int i, double K, const double uf[3], const double fExplicit[3], const double fStress[3])
{
    FixCfdDragImplicit* fix = impl_->fluid;
    fix->Ksl()[i] = K;
    for (int k = 0; k < 3; k++)
    {
        fix->uf()[i][k] = uf[k];
        fix->fExplicit()[i][k] = fExplicit[k];
        fix->fStress()[i][k] = fStress[k];
    }
}

void DemEngine::fluidForce(int i, double f[3]) const
{
    FixCfdDragImplicit* fix = impl_->fluid;
    const double* v = impl_->lmp->atom->v[i];
    for (int k = 0; k < 3; k++)
        f[k] = fix->Ksl()[i] * (fix->uf()[i][k] - v[k]) + fix->fExplicit()[i][k] + fix->fStress()[i][k];
}

double DemEngine::pairProperty(const std::string& name, int typeI, int typeJ, double fallback) const
{
    auto* property = static_cast<LAMMPS_NS::FixPropertyGlobal*>(impl_->lmp->modify->find_fix_property(
        name.c_str(), "property/global", "peratomtypepair", 0, 0, "cfd coupling", false));
    if (!property || typeI < 1 || typeJ < 1 || typeI > property->size_array_rows
        || typeJ > property->size_array_cols)
        return fallback;
    return property->compute_array(typeI - 1, typeJ - 1);
}

double DemEngine::scalarProperty(const std::string& name, double fallback) const
{
    auto* property = static_cast<LAMMPS_NS::FixPropertyGlobal*>(impl_->lmp->modify->find_fix_property(
        name.c_str(), "property/global", "scalar", 0, 0, "cfd coupling", false));
    return property ? property->compute_scalar() : fallback;
}

std::string DemEngine::variable(const std::string& name, const std::string& fallback) const
{
    std::vector<char> key(name.begin(), name.end());
    key.push_back('\0');
    const char* value = impl_->lmp->input->variable->retrieve(key.data());
    return value ? std::string(value) : fallback;
}

std::vector<DemEngine::WallForce> DemEngine::wallForces() const
{
    // fix wall/gran's store_force keeps each particle's wall force in the fix
    // property/atom force_<ID> (zeroed, then summed, at every step)
    LAMMPS_NS::Modify* modify = impl_->lmp->modify;
    std::vector<WallForce> walls;
    for (int f = 0; f < modify->nfix; f++)
    {
        const LAMMPS_NS::Fix* wall = modify->fix[f];
        if (std::strncmp(wall->style, "wall/gran", 9) != 0) continue;
        const std::string stored = std::string("force_") + wall->id;
        const LAMMPS_NS::Fix* store = modify->find_fix_id_style(stored.c_str(), "property/atom");
        if (!store || !store->array_atom) continue;
        WallForce w{wall->id, {0.0, 0.0, 0.0}};
        for (int i = 0; i < nLocal(); i++)
            for (int k = 0; k < 3; k++) w.force[k] += store->array_atom[i][k];
        walls.push_back(w);
    }
    return walls;
}

const double* DemEngine::fluidImpulse(int i) const { return impl_->fluid->fluidImpulse()[i]; }

void DemEngine::resetFluidImpulse()
{
    double** J = impl_->fluid->fluidImpulse();
    for (int i = 0; i < nLocal(); i++) J[i][0] = J[i][1] = J[i][2] = 0.0;
}

} // namespace cfddem
