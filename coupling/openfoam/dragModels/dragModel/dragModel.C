/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dragModel.H"

namespace Foam
{
namespace demCoupling
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}
}

Foam::demCoupling::dragModel::dragModel
(
    const dictionary&,
    const cfddem::drag::Fluid& fluid
)
:
    fluid_(fluid)
{}
