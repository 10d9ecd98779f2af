/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dragModel.H"
#include "selectModel.H"

Foam::autoPtr<Foam::demCoupling::dragModel> Foam::demCoupling::dragModel::New
(
    const dictionary& dict,
    const cfddem::drag::Fluid& fluid
)
{
    return selectModel<dragModel>
    (
        dict,
        "dragModel",
        dict.get<word>("dragModel"),
        *dictionaryConstructorTablePtr_,
        dict,
        fluid
    );
}
