/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscous.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcDiv.H"
#include "fvcGrad.H"
#include "fvcLaplacian.H"

namespace Foam
{
namespace demCoupling
{
namespace forceModels
{
    defineTypeNameAndDebug(viscous, 0);
    addToRunTimeSelectionTable(forceModel, viscous, dictionary);
}
}
}

void Foam::demCoupling::forceModels::viscous::update
(
    const volVectorField& U,
    const volScalarField&,
    const dimensionedScalar& rho,
    const dimensionedScalar& nu
)
{
    divTau_ =
        rho.value()
       *(
            fvc::laplacian(nu, U)
          + fvc::div(nu*dev2(T(fvc::grad(U))))
        )().primitiveField();
}
