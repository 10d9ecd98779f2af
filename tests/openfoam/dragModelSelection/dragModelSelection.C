/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Application
    dragModelSelection

Description
    Test of the run-time selection of drag laws: reads a couplingProperties-
    style dictionary file, selects its dragModel, and checks the selected law
    against the plain C++ law of the same name (coupling/core) over a grid of
    voidages and slips. Prints one CHECK line per sample; exits 1 on a mismatch.
    Bad dictionaries must end in OpenFOAM's FatalIOError, naming the file,
    the keyword and the value (the ctest cases check the message).

Usage
    dragModelSelection <dictionary file>

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "dragModel.H"
#include "cfddem/drag.h"
#include "exitOnFailures.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::noCheckProcessorDirectories();
    argList::addArgument("dict", "couplingProperties-style dictionary file");
    argList args(argc, argv);

    const fileName dictFile(args[1]);
    IFstream is(dictFile);
    if (!is.good())
    {
        FatalErrorInFunction << "Cannot open " << dictFile << exit(FatalError);
    }
    const dictionary dict(is);

    const dictionary& fluidDict = dict.subDict("fluid");
    const cfddem::drag::Fluid air{fluidDict.get<scalar>("rho"), fluidDict.get<scalar>("mu")};

    autoPtr<demCoupling::dragModel> model = demCoupling::dragModel::New(dict, air);

    const word name(dict.get<word>("dragModel"));
    const scalar d = 580e-6;
    label failures = 0;
    for (const scalar eps : {0.36, 0.45, 0.7, 0.85, 1.0})
    {
        for (const scalar slip : {0.0, 0.1, 1.0, 5.0})
        {
            const scalar reference =
                name == "DiFelice"
              ? cfddem::drag::diFeliceCoefficient(air, d, eps, slip)
              : cfddem::drag::gidaspowCoefficient(air, d, eps, slip);
            const scalar K = model->coefficient(d, eps, slip);
            const bool ok = mag(K - reference) <= 1e-14*mag(reference);
            if (!ok) ++failures;
            Info<< "CHECK " << name << "_eps" << eps << "_slip" << slip
                << " measured=" << K << " reference=" << reference
                << (ok ? " PASS" : " FAIL") << nl;
        }
    }
    exitOnFailures(failures);
    return 0;
}
