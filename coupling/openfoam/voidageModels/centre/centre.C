/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "centre.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace demCoupling
{
namespace voidageModels
{
    defineTypeNameAndDebug(centre, 0);
    addToRunTimeSelectionTable(voidageModel, centre, dictionary);
}
}
}
