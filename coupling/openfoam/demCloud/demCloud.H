/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::demCloud

Description
    The DEM particles as the gas sees them, in the manner of CFDEMcoupling's
    cfdemCloud: LIGGGHTS runs as a library on every rank of the solver's MPI
    job, and each coupling interval (DESIGN, "One coupling step")
        DEM runs N steps -> x, v, r go to the ranks whose cells they touch
        -> locate (OpenFOAM's meshSearch) -> voidage -> forces per particle
        -> forces back to the particle's DEM rank -> the gas solve takes
        the drag source.
    Parallel exchange is many-to-many: a particle goes only to the ranks
    whose mesh bounding box its sphere overlaps, so traffic per rank scales
    with the particles per rank. The rank holding the cell of a particle's
    centre computes its forces (SPEC section 4, Feng et al.).

    Read from constant/couplingProperties (the annotated reference is
    cases/bubblingBed/constant/couplingProperties):
    \verbatim
        demInput          "DEM/in.bed";   // LIGGGHTS input, case-relative
        modelType         A;              // A (default) or B, SPEC section 3
        dragModel         DiFelice;
        voidageModel      divided;
        momentumCoupling  implicit;
        forceModels       (pressureGradient);
        minVoidage        0.2;            // optional floor of eps
        demCommands       ((0.2 "include cohesionOn.in"));  // optional: at t = 0.2 s
        demScreen         false;          // optional: LIGGGHTS to stdout
        checkpointInterval 0.1;           // optional: default every write
        checkpointsKept   3;              // optional: default 0, all
    \endverbatim

    At every write time it writes a checkpoint (writeCheckpoint); a run that
    starts at a time > 0 goes on from that time's checkpoint (the DEM input
    must read_restart ${restartFile}) and stops with an error if there is
    none.

SourceFiles
    demCloud.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_demCloud_H
#define demCoupling_demCloud_H

#include "IOdictionary.H"
#include "volFields.H"
#include "DynamicList.H"
#include "OFstream.H"
#include "PtrList.H"
#include "boundBox.H"
#include "Tuple2.H"
#include "meshSearch.H"
#include "dragModel.H"
#include "voidageModel.H"
#include "momentumCoupling.H"
#include "forceModel.H"
#include "couplingFields.H"
#include "cfddem/demEngine.h"

#include <memory>

namespace Foam
{
namespace demCoupling
{

class demCloud
{
public:

    //- Wall time (s) of the parts of the coupling, summed over the run
    struct timings
    {
        scalar dem = 0, exchange = 0, locate = 0, voidage = 0, forces = 0;
        scalar coupling() const { return exchange + locate + voidage + forces; }
    };

    //- How the ranks share the particles, over the run's coupling steps: the
    //  most particles a rank owns against the mean, and the particles whose
    //  centre lies outside their rank's cells (coupled on another rank)
    struct balanceStats
    {
        label steps = 0;
        scalar sumRatio = 0, worstRatio = 0;
        scalar particleSteps = 0, offRankSteps = 0;
        label lastMax = 0, lastOffRank = 0;
        //- This rank's payload sent to other ranks by the coupling's
        //  exchanges (particles to cells, forces back), bytes
        scalar bytesSent = 0;
        scalar meanRatio() const { return steps ? sumRatio/steps : 1; }
        scalar offRankFraction() const
        {
            return particleSteps > 0 ? offRankSteps/particleSteps : 0;
        }
    };

    //- The cells whose voidage fell below minVoidage and were clipped to it,
    //  over the run's voidage updates: the solid volume the gas did not see
    struct voidageFloorStats
    {
        label steps = 0;            // voidage updates with a clipped cell
        scalar cellSteps = 0;       // clipped cells, summed over the steps
        scalar worstDropped = 0;    // m3, the most solid volume dropped in a step
        scalar worstFraction = 0;   // of the particles' volume, in that step
    };

private:

        const fvMesh& mesh_;
        IOdictionary dict_;
        const dimensionedScalar rho_;
        const dimensionedScalar nu_;
        const bool modelA_;
        const scalar minVoidage_;
        bool ownsMpi_;
        std::unique_ptr<cfddem::DemEngine> dem_;
        label demStepsPerCfdStep_;
        autoPtr<dragModel> drag_;
        autoPtr<voidageModel> voidage_;
        autoPtr<momentumCoupling> coupling_;
        PtrList<forceModel> forces_;
        const meshSearch search_;

        //- Bounds of every rank's mesh, for the many-to-many exchange
        List<boundBox> procBounds_;

        //- Centre cell of each particle (by DEM id) at the last locate, the
        //  seed of the next search, valid where locatedAt_ holds the number
        //  of that locate (locates_): dense by id, so that no table is built
        //  and freed every interval
        labelList cellOfId_;
        labelList locatedAt_;
        label locates_;

        volScalarField voidfraction_;
        couplingFields fields_;

        //- Particles that visit this rank, stride recordSize: x v r J index id
        DynamicList<scalar> visitors_;
        DynamicList<label> visitorOrigin_;
        labelList visitorCell_;

        //- The exchanges' buffers (per destination rank, and the replies
        //  received), kept from one interval to the next: built anew, their
        //  growth and first touch of fresh pages cost as much as the rest of
        //  the coupling on one rank
        List<DynamicList<scalar>> toCells_;
        List<DynamicList<scalar>> toParticles_;
        DynamicList<scalar> replies_;

        //- Momentum (N s) bookkeeping of SPEC section 4 over the run
        vector gasTaken_, gasPending_, particlesGiven_;

        label nParticles_;
        scalar particleMass_;

        //- LIGGGHTS commands run once when the run reaches their time
        //  (couplingProperties demCommands; a resumed run runs those before
        //  its start time again first), and how many have run
        List<Tuple2<scalar, string>> demCommands_;
        label demCommandsDone_;

        timings time_;
        balanceStats balance_;
        voidageFloorStats floor_;
        bool resumed_;
        scalar checkpointInterval_;
        label checkpointsKept_;
        mutable autoPtr<OFstream> log_;
        mutable autoPtr<OFstream> wallLog_;

    // Private Member Functions

        void checkTimeSteps();
        void readDemCommands();
        label demCommandsUntil(const scalar t) const;
        void runDemCommands();
        void runDemCommand(const string& line);
        void checkCellSize() const;
        void sendParticlesToCells();
        void locate();
        void computeVoidage();
        void computeForces
        (
            const volVectorField& U,
            const volScalarField& p,
            const bool giveToDem
        );
        void writeLog() const;
        void writeWallForces() const;
        //- The checkpoint of the start time, if the run goes on from one:
        //  the coupling's state back (writeCheckpoint), checked against the
        //  DEM and the mesh
        void readCheckpoint(const fileName& dir);

public:

    //- Run the DEM input and compute the initial voidage; U and p are the
    //  solver's (kinematic p), rho and nu the gas density and viscosity
    demCloud
    (
        const volVectorField& U,
        const volScalarField& p,
        const dimensionedScalar& rho,
        const dimensionedScalar& nu
    );

    ~demCloud();

    //- One coupling interval: DEM steps, exchange, voidage, forces
    void evolve(const volVectorField& U, const volScalarField& p);

    //- The particles' force on the gas (per unit density) is
    //  -implicitDrag() U + explicitForce(): the drag of the momentum
    //  coupling model
    tmp<volScalarField> implicitDrag() const;
    tmp<volVectorField> explicitForce() const;

    //- The fraction of -grad p the gas feels: eps in model A (the paper's
    //  Eq. 4, the particles feel the rest as -V_p grad p), 1 in model B
    tmp<volScalarField> pressureFraction() const;

    //- After the gas solve: account the momentum exchanged this step
    void gasSolved(const volVectorField& U);

    //- The folder of the checkpoint of a time (SPEC V9): <case>/checkpoints/<time>
    fileName checkpointDir(const word& timeName) const;
    //- At a write time, after the gas fields (which hold pendingDrag), if
    //  one is due (checkpointInterval): the DEM restart (particles, contact
    //  history, the fluid forces of the next interval) and the coupling's
    //  momentum counters; the oldest beyond checkpointsKept are removed
    void writeCheckpoint();
    //- Whether this run went on from a checkpoint
    bool resumed() const { return resumed_; }

    const volScalarField& voidfraction() const { return voidfraction_; }

    //- couplingProperties, for the models and the run's output
    const dictionary& dict() const { return dict_; }

    //- The DEM particles of this rank (read-only: positions, velocities,
    //  the fluid force they feel)
    const cfddem::DemEngine& dem() const { return *dem_; }

    //- Model A (particles feel -V_p grad p) or B (the drag divided by eps)
    bool modelA() const { return modelA_; }

    label demStepsPerCfdStep() const { return demStepsPerCfdStep_; }

    const timings& wallTimes() const { return time_; }
    const balanceStats& balance() const { return balance_; }
    const voidageFloorStats& voidageFloor() const { return floor_; }
    scalar minVoidage() const { return minVoidage_; }
    //- Bytes a rank sends per coupling step, mean and most over the ranks
    //  (collective: every rank calls it)
    void trafficPerStep(scalar& meanBytes, scalar& maxBytes) const;

    //- Relative momentum imbalance |taken - pending - given| / |given|
    scalar momentumImbalance() const;
};

} // End namespace demCoupling
} // End namespace Foam

#endif
