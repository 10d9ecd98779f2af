/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "pressureGradient.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"

namespace Foam
{
namespace demCoupling
{
namespace forceModels
{
    defineTypeNameAndDebug(pressureGradient, 0);
    addToRunTimeSelectionTable(forceModel, pressureGradient, dictionary);
}
}
}

void Foam::demCoupling::forceModels::pressureGradient::update
(
    const volVectorField&,
    const volScalarField& p,
    const dimensionedScalar& rho,
    const dimensionedScalar&
)
{
    gradP_ = rho.value()*fvc::grad(p)().primitiveField();
}
