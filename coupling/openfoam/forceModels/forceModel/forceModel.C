/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "forceModel.H"
#include "selectModel.H"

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
    return selectModel<forceModel>
    (
        dict,
        "forceModels",
        name,
        *dictionaryConstructorTablePtr_,
        dict
    );
}
