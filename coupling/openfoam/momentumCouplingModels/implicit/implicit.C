/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "implicit.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace demCoupling
{
namespace momentumCouplings
{
    defineTypeNameAndDebug(implicit, 0);
    addToRunTimeSelectionTable(momentumCoupling, implicit, dictionary);
}
}
}

Foam::tmp<Foam::volScalarField>
Foam::demCoupling::momentumCouplings::implicit::implicitCoefficient
(
    const couplingFields& f
) const
{
    return tmp<volScalarField>::New("implicitDrag", f.Ksl);
}

Foam::tmp<Foam::volVectorField>
Foam::demCoupling::momentumCouplings::implicit::explicitForce
(
    const couplingFields& f
) const
{
    return f.Ksl*f.Us - (f.deliveredDrag - f.pendingDrag);
}

Foam::tmp<Foam::volVectorField>
Foam::demCoupling::momentumCouplings::implicit::gasTaken
(
    const couplingFields& f,
    const volVectorField& U
) const
{
    return pending(f, U) + f.deliveredDrag - f.pendingDrag;
}

Foam::tmp<Foam::volVectorField>
Foam::demCoupling::momentumCouplings::implicit::pending
(
    const couplingFields& f,
    const volVectorField& U
) const
{
    return f.Ksl*(U - f.Us);
}
