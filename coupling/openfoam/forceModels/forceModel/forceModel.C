/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "forceModel.H"

namespace Foam
{
namespace demCoupling
{
    defineTypeNameAndDebug(forceModel, 0);
    defineRunTimeSelectionTable(forceModel, dictionary);
}
}

Foam::autoPtr<Foam::demCoupling::forceModel>
Foam::demCoupling::forceModel::New(const dictionary& dict, const word& name)
{
    Info<< "Selecting force model " << name << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "forceModels",
            name,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<forceModel>(cstrIter()(dict));
}
