/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "momentumCoupling.H"
#include "selectModel.H"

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
    return selectModel<momentumCoupling>
    (
        dict,
        "momentumCoupling",
        dict.get<word>("momentumCoupling"),
        *dictionaryConstructorTablePtr_,
        dict
    );
}
