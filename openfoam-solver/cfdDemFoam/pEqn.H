// Pressure equation of the volume-averaged continuity, d(eps)/dt + div(eps U) = 0,
// with U = HbyA - rAU grad p, so that the face flux
// eps_f U_f . S = eps_f HbyA_f . S - eps_f rAU_f grad(p)_f . S.
volScalarField rAU(1.0/UEqn.A());
surfaceScalarField voidfractionf("voidfractionf", fvc::interpolate(voidfraction));
surfaceScalarField Dp("Dp", voidfractionf*fvc::interpolate(rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField phiHbyA("phiHbyA", voidfractionf*fvc::flux(HbyA));

// fixedFluxPressure patches (the distributor) get the gradient that gives
// their flux U_b . S; it is the volume-averaged flux where eps_b = 1 there.
constrainPressure(p, U, phiHbyA, Dp);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p) == fvc::div(phiHbyA) + fvc::ddt(voidfraction)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
    }
}

p.relax();

// The cell velocity that carries the cell's fluxes: where the drag dominates
// and the voidage jumps (the cells above the distributor, bubble edges),
// HbyA - rAU grad p of the collocated solve drifts from phi/eps by tens of %.
U = fvc::reconstruct(phi)/voidfraction;
U.correctBoundaryConditions();
