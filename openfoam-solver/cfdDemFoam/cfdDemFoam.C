/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Application
    cfdDemFoam

Description
    Transient solver for the volume-averaged, incompressible, laminar gas of
    a gas-solid bed coupled to LIGGGHTS (SPEC sections 3-4): PIMPLE, the drag
    source semi-implicit in the momentum equation, model A (the paper's
    Eq. 4: the gas feels -eps grad p and the particles -V_p grad p) or B.

        d(eps)/dt + div(eps U) = 0
        d(eps U)/dt + div(eps U U) - div(eps nu grad U)
            = -eps_p grad p - F_fp/rho + eps g

    eps_p = eps in model A (the paper's -eps grad p), 1 in model B; with
    p the kinematic pressure (p/rho) and U the interstitial gas
    velocity. The particles and their coupling live in demCoupling::demCloud
    (constant/couplingProperties); the DEM input is a LIGGGHTS script.

Usage
    cfdDemFoam [-case dir]
    decomposePar && mpirun -np N cfdDemFoam -parallel

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fvcReconstruct.H"
#include "pimpleControl.H"
#include "demCloud.H"
#include "runOutput.H"
#include "runProgress.H"
#include "stopSignal.H"
#include "checkDdtSchemes.H"

int main(int argc, char *argv[])
{
    // first: a stop request (SIGUSR1) during the set-up must not end the process
    stopSignal stop;

    argList::addNote
    (
        "Volume-averaged gas coupled to LIGGGHTS particles (CFD-DEM)"
    );

    #include "setRootCaseLists.H"
    #include "createTime.H"
    // The log keeps 10 digits whatever writePrecision the fields are written
    // with (Time sets both; our cases write 17, so that a run going on from
    // a checkpoint reads them back to the bit)
    Sout.precision(10);
    Serr.precision(10);
    Pout.precision(10);
    Perr.precision(10);
    #include "createMesh.H"
    checkDdtSchemes(mesh);

    pimpleControl pimple(mesh);

    #include "createFields.H"

    Info<< "\nStarting time loop\n" << endl;

    runProgress progress(runTime);

    while (runTime.run())
    {
        stop.check(runTime);
        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        cloud.evolve(U, p);

        progress.startCfd();
        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }
        cloud.gasSolved(U);
        output.write();
        progress.stopCfd();

        runTime.write();
        // the last step writes whatever the write interval: a run that reaches
        // endTime ends with its fields and its checkpoint there (a stop signal
        // moves endTime out of reach, stopSignal.H)
        if
        (
            !runTime.writeTime()
         && runTime.value() > runTime.endTime().value() - 0.5*runTime.deltaTValue()
        )
        {
            runTime.writeNow();
        }

        if (runTime.writeTime())
        {
            // a checkpoint (SPEC V9): the gas fields just written, the run's
            // file flushed, the DEM and the coupling's state
            output.flush();
            cloud.writeCheckpoint();
            progress.report(cloud);
        }
        else if (progress.due())
        {
            progress.report(cloud);
        }
    }

    if (!runTime.writeTime())
    {
        progress.report(cloud);
    }
    Info<< "End\n" << endl;

    return 0;
}
