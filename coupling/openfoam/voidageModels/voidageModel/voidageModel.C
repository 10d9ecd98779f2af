/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "voidageModel.H"
#include "selectModel.H"

namespace Foam
{
namespace demCoupling
{
    defineTypeNameAndDebug(voidageModel, 0);
    defineRunTimeSelectionTable(voidageModel, dictionary);
}
}

Foam::demCoupling::voidageModel::voidageModel
(
    const dictionary&,
    const fvMesh& mesh
)
:
    mesh_(mesh)
{}

Foam::autoPtr<Foam::demCoupling::voidageModel>
Foam::demCoupling::voidageModel::New
(
    const dictionary& dict,
    const fvMesh& mesh
)
{
    return selectModel<voidageModel>
    (
        dict,
        "voidageModel",
        dict.get<word>("voidageModel"),
        *dictionaryConstructorTablePtr_,
        dict,
        mesh
    );
}
