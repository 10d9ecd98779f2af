// SIGUSR1 asks cfdDemFoam to stop at its next write time, after that time's fields and
// checkpoint (SPEC V9), so that the run goes on from there (Allrun -resume) on the write
// times it would have had: a cluster job sends it before its wall-time limit
// (etc/slurm/cfdDemJob). The signal may reach some ranks only (those of the job's first
// node): the request is reduced over the ranks once a step.
#ifndef cfdDemFoam_stopSignal_H
#define cfdDemFoam_stopSignal_H

#include "Time.H"
#include "PstreamReduceOps.H"

#include <csignal>

namespace Foam
{

class stopSignal
{
    static volatile std::sig_atomic_t received_;
    static void handler(int) { received_ = 1; }

    bool requested_ = false;

public:
    stopSignal()
    {
        std::signal(SIGUSR1, handler);
    }

    // Before the time step: a request that has reached any rank makes every rank stop at
    // the next write time, unless that lies beyond endTime (the run then ends there anyway).
    void check(Time& runTime)
    {
        if (requested_)
        {
            return;
        }
        label flag = received_;
        reduce(flag, maxOp<label>());
        if (!flag)
        {
            return;
        }
        requested_ = true;
        const scalar t = runTime.value();
        const scalar start = runTime.startTime().value();
        const scalar interval = runTime.controlDict().get<scalar>("writeInterval");
        const scalar next = start + (std::floor((t - start)/interval + 1e-9) + 1)*interval;
        if (next > runTime.endTime().value() + 0.5*runTime.deltaTValue())
        {
            Info<< "SIGUSR1 at t = " << t << " s: the next write time is endTime" << nl << endl;
            return;
        }
        Info<< "SIGUSR1 at t = " << t << " s: stopping at the next write time, t = " << next
            << " s, after its checkpoint" << nl << endl;
        runTime.stopAt(Time::stopAtControls::saNextWrite);
    }
};

volatile std::sig_atomic_t stopSignal::received_ = 0;

} // End namespace Foam

#endif
