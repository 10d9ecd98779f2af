/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "voidageModel.H"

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
    const word modelType(dict.get<word>("voidageModel"));

    Info<< "Selecting voidage model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "voidageModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<voidageModel>(cstrIter()(dict, mesh));
}
