/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    runProgress

Description
    The progress line a long CFD-DEM run prints at each write, and between
    writes every controlDict `progressInterval` seconds of wall time
    (default 300; 0: at writes only): simulated time, percent done, ETA,
    and where the wall time went (DEM, coupling, CFD), e.g.
        Progress: t = 0.25 s of 1 s (25.0 %), ETA 00:03:10 | wall 63 s:
        DEM 41 s (65 %), coupling 9 s (14 %), CFD 13 s (21 %)
    The master's clock decides when a line is due, for every rank, since the
    report gathers from all of them; it is asked every dueCheckSteps steps
    only, which spares the ranks a collective each step.

\*---------------------------------------------------------------------------*/

#ifndef runProgress_H
#define runProgress_H

#include "Time.H"
#include "demCloud.H"

#include <chrono>
#include <algorithm>
#include <cstdio>

class runProgress
{
    using clock = std::chrono::steady_clock;

    const Foam::Time& runTime_;
    const Foam::scalar startTime_;
    const clock::time_point wallStart_;
    const Foam::scalar interval_;
    Foam::scalar lastReport_ = 0;
    Foam::label dueCalls_ = 0;
    static constexpr Foam::label dueCheckSteps = 10;
    clock::time_point cfdStart_;
    Foam::scalar cfd_ = 0;
    Foam::label steps_ = 0;

    static Foam::scalar since(const clock::time_point& t)
    {
        return std::chrono::duration<double>(clock::now() - t).count();
    }

public:

    explicit runProgress(const Foam::Time& runTime)
    :
        runTime_(runTime),
        startTime_(runTime.value()),
        wallStart_(clock::now()),
        interval_
        (
            runTime.controlDict().lookupOrDefault<Foam::scalar>
            (
                "progressInterval", 300
            )
        ),
        cfdStart_(wallStart_)
    {
        if (interval_ < 0)
        {
            FatalIOErrorInFunction(runTime.controlDict())
                << "progressInterval is " << interval_ << "; it must be the"
                << " wall-clock seconds between progress lines, or 0 for a"
                << " line at each write only" << Foam::exit(Foam::FatalIOError);
        }
    }

    //- Whether a progress line is due between writes (the same answer on
    //  every rank)
    bool due()
    {
        if (interval_ <= 0 || ++dueCalls_ % dueCheckSteps != 0)
        {
            return false;
        }
        bool now = since(wallStart_) - lastReport_ >= interval_;
        Foam::Pstream::scatter(now);
        return now;
    }

    void startCfd() { cfdStart_ = clock::now(); }
    void stopCfd() { cfd_ += since(cfdStart_); steps_++; }

    Foam::scalar cfdSeconds() const { return cfd_; }

    void report(const Foam::demCoupling::demCloud& cloud)
    {
        const Foam::demCoupling::demCloud::timings& t = cloud.wallTimes();
        using Foam::scalar;
        const scalar wall = since(wallStart_);
        lastReport_ = wall;
        const scalar span = runTime_.endTime().value() - startTime_;
        const scalar done = span > 0 ? (runTime_.value() - startTime_)/span : 1;
        const scalar eta = done > 0 ? wall*(1 - done)/done : 0;
        const long s = long(eta + 0.5);
        char etaText[32];
        std::snprintf(etaText, sizeof etaText, "%02ld:%02ld:%02ld", s/3600, (s/60)%60, s%60);
        auto share = [wall](scalar x) { return wall > 0 ? 100*x/wall : 0; };
        char line[512];
        std::snprintf
        (
            line, sizeof line,
            "Progress: t = %g s of %g s (%.1f %%), ETA %s | wall %.1f s: "
            "DEM %.1f s (%.0f %%), coupling %.1f s (%.0f %%), CFD %.1f s (%.0f %%)",
            runTime_.value(), runTime_.endTime().value(), 100*done, etaText, wall,
            t.dem, share(t.dem), t.coupling(), share(t.coupling()), cfd_, share(cfd_)
        );
        Foam::Info<< line << Foam::nl;
        // The benchmark's split, per coupling interval (one CFD step)
        const scalar n = steps_ > 0 ? scalar(steps_) : 1;
        std::snprintf
        (
            line, sizeof line,
            "Per coupling interval (ms): DEM %.3f exchange %.3f locate %.3f "
            "voidage %.3f forces %.3f CFD %.3f; coupling overhead %.1f %% of the total",
            1e3*t.dem/n, 1e3*t.exchange/n, 1e3*t.locate/n, 1e3*t.voidage/n,
            1e3*t.forces/n, 1e3*cfd_/n,
            100*(t.coupling() + cfd_)/std::max(t.dem + t.coupling() + cfd_, 1e-300)
        );
        Foam::Info<< line << Foam::nl;
        const Foam::demCoupling::demCloud::voidageFloorStats& floor = cloud.voidageFloor();
        if (floor.steps > 0)
        {
            std::snprintf
            (
                line, sizeof line,
                "Voidage floor: minVoidage %g clipped %.0f cell(s) at %ld of the "
                "run's voidage updates; at most %.4g m3 of solid (%.3g %% of the "
                "particles' volume) dropped in one",
                cloud.minVoidage(), floor.cellSteps, long(floor.steps),
                floor.worstDropped, 100*floor.worstFraction
            );
            Foam::Info<< line << Foam::nl;
        }
        if (Foam::Pstream::parRun())
        {
            const Foam::demCoupling::demCloud::balanceStats& b = cloud.balance();
            Foam::scalar meanBytes = 0, maxBytes = 0;
            cloud.trafficPerStep(meanBytes, maxBytes);
            std::snprintf
            (
                line, sizeof line,
                "Balance: particles per rank max/mean %.3f (mean over the steps), "
                "%.3f at worst; %.2f %% of the particle centres outside their "
                "rank's cells",
                b.meanRatio(), b.worstRatio, 100*b.offRankFraction()
            );
            Foam::Info<< line << Foam::nl;
            std::snprintf
            (
                line, sizeof line,
                "Traffic: the coupling sends %.1f kB a rank per coupling step "
                "(mean over the ranks), %.1f kB at most",
                meanBytes/1e3, maxBytes/1e3
            );
            Foam::Info<< line << Foam::nl;
        }
        Foam::Info<< Foam::endl;
    }
};

#endif
