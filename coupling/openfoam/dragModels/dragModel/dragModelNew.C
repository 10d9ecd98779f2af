/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dragModel.H"

Foam::autoPtr<Foam::demCoupling::dragModel> Foam::demCoupling::dragModel::New
(
    const dictionary& dict,
    const cfddem::drag::Fluid& fluid
)
{
    const word modelType(dict.get<word>("dragModel"));

    Info<< "Selecting drag model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "dragModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<dragModel>(cstrIter()(dict, fluid));
}
