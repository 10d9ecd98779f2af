// The DEM side of the coupling as seen by the CFD side: a LIGGGHTS instance run as a
// library on the solver's MPI communicator, behind plain types only (DESIGN: the DEM
// adapter is the one place that includes LIGGGHTS; this header includes neither LIGGGHTS
// nor OpenFOAM, so the two never meet in one translation unit).
//
// Particles are indexed 0..nLocal()-1 on each rank, in LIGGGHTS' own order; an index is
// valid until the next run(). The fluid forces go to LIGGGHTS' `fix cfd/drag/implicit`
// (liggghts-plugins), which applies Ksl (uf - v) + fExplicit + fStress at every DEM step.
#ifndef CFDDEM_DEM_ENGINE_H
#define CFDDEM_DEM_ENGINE_H

#include <mpi.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cfddem {

// A DEM input that the coupling cannot run with, e.g. no time step or a contact model
// whose contact time is unknown. what() names the file and the offending setting.
struct DemInputError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

class DemEngine
{
public:
    // Runs the LIGGGHTS input script (its directory becomes LIGGGHTS' working directory
    // for the script's relative paths); LIGGGHTS' log goes to logFile, its screen output
    // is suppressed unless echoScreen. A restartFile (a checkpoint of writeRestart) is
    // given to the input as the index variable restartFile, which wins over the input's
    // own definition: the input must read_restart ${restartFile}.
    DemEngine(MPI_Comm comm, const std::string& inputScript, const std::string& logFile, bool echoScreen,
              const std::string& restartFile = "");
    ~DemEngine();
    DemEngine(const DemEngine&) = delete;
    DemEngine& operator=(const DemEngine&) = delete;

    const std::string& inputScript() const;
    double timestep() const;          // s

    // Shortest contact time of the input's spring model (SPEC section 2: linear spring
    // k_n, t_c = pi sqrt(m_eff / k_n), m_eff = m/2 of the lightest particle present).
    // Throws DemInputError when the input gives no k_n (e.g. a Hertz model).
    double contactTime() const;

    // Runs n DEM steps with the fluid forces last set.
    void run(long long n);
    // One LIGGGHTS input line (e.g. "include cohesionOn.in"), run in the input's folder; the
    // next run() sets up again (forces, neighbour lists), so that changed fixes take effect.
    void command(const std::string& line);

    // A LIGGGHTS restart of the particles, their contact history and the fluid forces of
    // the next interval; the next run() sets up again, as a run from this file does first,
    // so that the two go on alike.
    void writeRestart(const std::string& file);
    // The DEM's time step count (a restart keeps it).
    long long step() const;

    int nLocal() const;
    long long nGlobal() const;
    const double* position(int i) const;
    const double* velocity(int i) const;
    double radius(int i) const;
    double mass(int i) const;
    long long id(int i) const;

    // Fluid forces on particle i for the next run(): K (N s/m), uf (m/s), fExplicit and
    // fStress (N), see fix cfd/drag/implicit.
    void setFluidForce(int i, double K, const double uf[3], const double fExplicit[3], const double fStress[3]);
    // The fluid force (N) particle i feels now: Ksl (uf - v) + fExplicit + fStress.
    void fluidForce(int i, double f[3]) const;
    // Value of a `fix property/global <name> peratomtypepair` for atom types i, j (1-based),
    // or fallback when the input defines no such property (e.g. hamakerConstant) or the
    // types lie outside its matrix (an input with fewer atom types).
    double pairProperty(const std::string& name, int typeI, int typeJ, double fallback) const;
    // Value of a `fix property/global <name> scalar`, or fallback when the input has none
    // (e.g. cohesion vdw's realNormalStiffness, given only for stiffness-consistent cohesion).
    double scalarProperty(const std::string& name, double fallback) const;
    // Value of the input's variable <name> (its current one for an index variable), or
    // fallback when the input defines none.
    std::string variable(const std::string& name, const std::string& fallback) const;
    // The force (N) of each `fix wall/gran ... store_force yes` on this rank's particles at
    // the last DEM step (contact and cohesion), by the fix's ID, in the input's order; walls
    // without store_force are left out.
    struct WallForce
    {
        std::string wall;
        double force[3];
    };
    std::vector<WallForce> wallForces() const;
    // Drag impulse (N s) fix cfd/drag/implicit gave particle i since the last reset.
    const double* fluidImpulse(int i) const;
    void resetFluidImpulse();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace cfddem

#endif
