#include "readGravitationalAcceleration.H"

Info<< "Reading transportProperties\n" << endl;
IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);
// Gas density (kg/m^3) and kinematic viscosity (m^2/s); SPEC section 3: air
const dimensionedScalar rho("rho", dimDensity, transportProperties);
const dimensionedScalar nu("nu", dimViscosity, transportProperties);

Info<< "Reading field p (kinematic, p/rho)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U (interstitial gas velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

demCoupling::demCloud cloud(U, p, rho, nu);
const volScalarField& voidfraction = cloud.voidfraction();

// The run's HDF5 + XDMF file (couplingProperties output{}, docs/hdf5-output.md)
demCoupling::runOutput output(cloud, U, p, rho, nu);

// Volume-averaged (superficial) flux eps_f U_f . S
surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::interpolate(voidfraction)*fvc::flux(U)
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());
