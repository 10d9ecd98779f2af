/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "momentumCoupling.H"

namespace Foam
{
namespace demCoupling
{
    defineTypeNameAndDebug(momentumCoupling, 0);
    defineRunTimeSelectionTable(momentumCoupling, dictionary);
}
}

Foam::autoPtr<Foam::demCoupling::momentumCoupling>
Foam::demCoupling::momentumCoupling::New(const dictionary& dict)
{
    const word modelType(dict.get<word>("momentumCoupling"));

    Info<< "Selecting momentum coupling " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "momentumCoupling",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<momentumCoupling>(cstrIter()(dict));
}
