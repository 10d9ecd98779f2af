/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "couplingFields.H"

namespace
{

Foam::IOobject fieldIO
(
    const Foam::fvMesh& mesh,
    const Foam::word& name,
    const Foam::IOobject::writeOption write = Foam::IOobject::NO_WRITE
)
{
    return Foam::IOobject
    (
        name,
        mesh.time().timeName(),
        mesh,
        Foam::IOobject::NO_READ,
        write
    );
}

}

Foam::demCoupling::couplingFields::couplingFields(const fvMesh& mesh)
:
    // Ksl and Us written: the gas's face balance in the packed-bed check
    // (tests/validation/packedBalance.py)
    Ksl
    (
        fieldIO(mesh, "Ksl", Foam::IOobject::AUTO_WRITE),
        mesh,
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    Us
    (
        fieldIO(mesh, "Us", Foam::IOobject::AUTO_WRITE),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    ),
    explicitDrag
    (
        // written: the packed-bed balance check (tests/validation/packedBalance.py)
        fieldIO(mesh, "particleDrag", Foam::IOobject::AUTO_WRITE),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    ),
    deliveredDrag
    (
        fieldIO(mesh, "deliveredDrag"),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    ),
    pendingDrag
    (
        // written at write times: the drag the gas took and the DEM still
        // owes, part of a checkpoint (SPEC V9; demCloud reads it back)
        fieldIO(mesh, "pendingDrag", Foam::IOobject::AUTO_WRITE),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    )
{}
