/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::runOutput

Description
    The run's HDF5 file (docs/hdf5-output.md) and its XDMF companion: the
    run's parameters and mesh once, the bed pressure drop and the probe
    voidage after every CFD step, and snapshots of the particles and the gas
    fields at every snapshot interval. The writing itself is cfddem::RunFile
    (coupling/hdf5, plain C++); this class gathers what it writes from the
    OpenFOAM fields and the DEM particles.

    Read from the optional sub-dictionary output of
    constant/couplingProperties (every key optional):
    \verbatim
        output
        {
            enabled           true;
            file              "postProcessing/cfdDem.h5";   // case-relative
            snapshotInterval  0.01;   // s; default: controlDict writeInterval
            particleSnapshotInterval 0.05; // s, a whole multiple of
                              // snapshotInterval; default: snapshotInterval
            deflateLevel      4;      // snapshots: shuffle + deflate, 0 off
            snapshotPrecision single; // or double (the mesh, series: double)
            distributorHeight 0.0024; // m, z of the porous plate (default 0)
            analysisScale     1;      // a reduced bed: its settled height
                              // over the paper's 0.085 m; scales the default
                              // probe height and the analyses' bubble bands
            probeLocation     (0.0252 0.0029 0.0674); // default: the centre
                              // of the width and the thickness, 0.065 m x
                              // analysisScale above the distributor (SPEC A1)
            inletPatch        inlet;  // the pressure drop: inlet - outlet
            outletPatch       outlet;
        }
    \endverbatim

SourceFiles
    runOutput.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_runOutput_H
#define demCoupling_runOutput_H

#include "demCloud.H"
#include "cfddem/runFile.h"

#include <memory>

namespace Foam
{
namespace demCoupling
{

class runOutput
{
        const demCloud& cloud_;
        const volVectorField& U_;
        const volScalarField& p_;
        const dimensionedScalar rho_;
        const dimensionedScalar nu_;
        const dictionary dict_;
        const bool enabled_;
        scalar interval_;
        scalar particleInterval_;
        label nextSnapshot_;
        label nextParticleSnapshot_;
        label inletPatch_;
        label outletPatch_;
        label probeCell_;
        //- The Hamaker constants last written (beads, slot faces, side walls)
        //  and the time since which they act (-1: none written yet)
        FixedList<scalar, 3> hamaker_;
        scalar hamakerFrom_;
        //- The inlet's superficial velocity last written and the time since
        //  which it holds (-1: none written yet; Allrun -ramp changes it)
        scalar superficialVelocity_;
        scalar superficialVelocityFrom_;
        const scalar startTime_;
        std::unique_ptr<cfddem::RunFile> file_;
        //- The file's row of each of this rank's cells where the run goes on
        //  split otherwise than the split that wrote the file (the file keeps
        //  that split's cell order); empty: this rank's cells follow the lower
        //  ranks' in their own order
        labelList fileRows_;

    // Private Member Functions

        label patch(const word& key, const word& defaultName) const;
        cfddem::SnapshotStorage snapshotStorage() const;
        //- Going on from a checkpoint: the file is of this mesh and these beads
        void checkResumedFile() const;
        scalar analysisScale() const;
        void writeParameters(const point& probe);
        void writeHamakerConstants();
        void writeSuperficialVelocity();
        void writeMesh();
        //- Going on from a checkpoint: where the file holds each cell (by its
        //  centre, OpenFOAM's mesh search), fileRows_ when not in rank order
        void mapCellsToFile();
        //- This rank's gas at a snapshot; all of it on the master, in the
        //  file's cell order, where fileRows_ says the split is another
        cfddem::GasRows gasRows() const;
        //- A snapshot now, with the particles when theirs is due; schedules
        //  the next
        void writeSnapshot();
        cfddem::ParticleRows particleRows() const;
        scalar pressureDrop() const;
        scalar probeVoidage() const;

public:

    //- Open the file and write the parameters, the mesh and the first
    //  snapshot (or, a run going on from a checkpoint, open the run's file
    //  and drop what came after it); U, p (kinematic), rho and nu
    //  (kinematic) are the solver's
    runOutput
    (
        const demCloud& cloud,
        const volVectorField& U,
        const volScalarField& p,
        const dimensionedScalar& rho,
        const dimensionedScalar& nu
    );

    //- Report what the snapshots took
    ~runOutput();

    //- After each CFD step: the series, and a snapshot when one is due
    void write();

    //- Write the buffered series (at a checkpoint: a run killed later loses
    //  none of the rows up to it)
    void flush();
};

} // End namespace demCoupling
} // End namespace Foam

#endif
