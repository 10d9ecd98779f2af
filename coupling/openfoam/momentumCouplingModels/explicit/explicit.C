/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "explicit.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace demCoupling
{
namespace momentumCouplings
{
    defineTypeNameAndDebug(explicitDrag, 0);
    addToRunTimeSelectionTable(momentumCoupling, explicitDrag, dictionary);
}
}
}

Foam::tmp<Foam::volScalarField>
Foam::demCoupling::momentumCouplings::explicitDrag::implicitCoefficient
(
    const couplingFields& f
) const
{
    return volScalarField::New
    (
        "implicitDrag",
        f.Ksl.mesh(),
        dimensionedScalar(f.Ksl.dimensions(), Zero)
    );
}

Foam::tmp<Foam::volVectorField>
Foam::demCoupling::momentumCouplings::explicitDrag::explicitForce
(
    const couplingFields& f
) const
{
    return -f.explicitDrag;
}

Foam::tmp<Foam::volVectorField>
Foam::demCoupling::momentumCouplings::explicitDrag::gasTaken
(
    const couplingFields& f,
    const volVectorField& U
) const
{
    return pending(f, U);
}

Foam::tmp<Foam::volVectorField>
Foam::demCoupling::momentumCouplings::explicitDrag::pending
(
    const couplingFields& f,
    const volVectorField&
) const
{
    return tmp<volVectorField>::New("pendingDrag", f.explicitDrag);
}
