/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "couplingFields.H"

namespace
{

Foam::IOobject fieldIO(const Foam::fvMesh& mesh, const Foam::word& name)
{
    return Foam::IOobject
    (
        name,
        mesh.time().timeName(),
        mesh,
        Foam::IOobject::NO_READ,
        Foam::IOobject::NO_WRITE
    );
}

}

Foam::demCoupling::couplingFields::couplingFields(const fvMesh& mesh)
:
    Ksl(fieldIO(mesh, "Ksl"), mesh, dimensionedScalar(dimless/dimTime, Zero)),
    Us(fieldIO(mesh, "Us"), mesh, dimensionedVector(dimVelocity, Zero)),
    explicitDrag
    (
        fieldIO(mesh, "explicitDrag"),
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
        fieldIO(mesh, "pendingDrag"),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    ),
    stressForce
    (
        fieldIO(mesh, "stressForce"),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    )
{}
