/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Description
    The end of an OpenFOAM test application: FatalError where checks failed,
    "All passed" and exit 0 otherwise. Not main's return value: argList's
    destructor ends the run with Pstream::exit(0) (OpenFOAM v1912), which would
    turn a failure into exit 0.

\*---------------------------------------------------------------------------*/

#ifndef cfdDemTestsExitOnFailures_H
#define cfdDemTestsExitOnFailures_H

#include "error.H"
#include "messageStream.H"

inline void exitOnFailures(const Foam::label failures)
{
    if (failures)
    {
        FatalErrorInFunction
            << failures << " check(s) failed" << Foam::exit(Foam::FatalError);
    }
    Foam::Info<< "All passed" << Foam::endl;
}

#endif
