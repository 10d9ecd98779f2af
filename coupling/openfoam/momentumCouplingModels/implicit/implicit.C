/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "implicit.H"
#include "addToRunTimeSelectionTable.H"
#include "fvMatrices.H"
#include "fvmSup.H"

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

Foam::tmp<Foam::fvVectorMatrix>
Foam::demCoupling::momentumCouplings::implicit::gasSource
(
    const couplingFields& f,
    volVectorField& U
) const
{
    return
        fvm::Sp(-f.Ksl, U)
      + f.Ksl*f.Us
      - (f.deliveredDrag - f.pendingDrag);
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
