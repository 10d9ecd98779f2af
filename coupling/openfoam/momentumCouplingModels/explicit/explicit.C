/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "explicit.H"
#include "addToRunTimeSelectionTable.H"
#include "fvMatrices.H"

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

Foam::tmp<Foam::fvVectorMatrix>
Foam::demCoupling::momentumCouplings::explicitDrag::gasSource
(
    const couplingFields& f,
    volVectorField& U
) const
{
    tmp<fvVectorMatrix> tEqn(new fvVectorMatrix(U, U.dimensions()*dimVolume/dimTime));
    tEqn.ref() -= f.explicitDrag;
    return tEqn;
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
