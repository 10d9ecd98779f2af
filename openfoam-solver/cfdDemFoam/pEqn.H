// Pressure equation of the volume-averaged continuity, d(eps)/dt + div(eps U) = 0.
// The momentum equation A U = H + F - eps_p grad p (eps_p = pressureFraction: eps in
// model A, 1 in B), written for the superficial velocity eps U,
// (A/eps) (eps U) = H + F - eps_p grad p, is taken at the faces with A/eps, H, the
// explicit forces F and eps_p each interpolated there:
//     phi = [H_f . S + F_f . S - eps_p,f snGrad(p) |S|] / (A/eps)_f.
// Interpolating A/eps (not eps/A): where the drag and the voidage jump between
// neighbouring cells (bubble edges, the bed surface) the face resists as the mean
// of the drag the particles of those cells get, not as the much smaller harmonic
// mean (which let the bed's pressure drop fall about 8 % below its weight).
const surfaceScalarField Dp("Dp", 1.0/fvc::interpolate(UEqn.A()/voidfraction));
const surfaceScalarField DpEps("DpEps", Dp*fvc::interpolate(pressureFraction));
// The ddt correction (as CFDEM's cfdemSolverPiso and OpenFOAM's pimpleFoam have
// it, for the Euler ddt of SPEC section 3): interpolate(H) carries the cells' old
// momentum eps_o U_o/dt, which differs from the face's own old flux phi_o/dt
// wherever the flux changes from cell to cell; without it a steady face balance
// reads eps_f |snGrad p| = drag + (phi - interpolate(eps U) . S)/(dt |S|), which
// depends on dt: in a packed column of 1 mm beads (dt 5e-5 s) it moved single
// cells' balance by up to 4.7 %. The correction is taken whole, not with
// OpenFOAM's weight 1 - |correction|/|phi| (v1912's fvc::ddtCorr): on faces that
// carry almost no flux (between columns of a packed bed) that weight switches on
// and off with round-off, and 2 ranks parted from serial by 0.5 % in a layer's
// balance. U is phi's reconstruction (below), so phi and U cannot drift apart.
surfaceScalarField ddtFluxCorrection
(
    "ddtFluxCorrection",
    (phi.oldTime() - fvc::flux(voidfraction.oldTime()*U.oldTime()))/runTime.deltaT()
);
forAll(ddtFluxCorrection.boundaryField(), patchi)
{
    if (U.boundaryField()[patchi].fixesValue())
    {
        ddtFluxCorrection.boundaryFieldRef()[patchi] = 0;
    }
}
surfaceScalarField phiHbyA
(
    "phiHbyA",
    Dp*(
        ((fvc::interpolate(UEqn.H()) + fvc::interpolate(bodyForce)) & mesh.Sf())
      + ddtFluxCorrection
    )
);
// Where the pressure does not fix the flux (inlet, walls, slip planes) it is the
// boundary's own eps_b U_b . S.
forAll(phiHbyA.boundaryField(), patchi)
{
    if (!p.boundaryField()[patchi].fixesValue() && !p.boundaryField()[patchi].coupled())
    {
        phiHbyA.boundaryFieldRef()[patchi] =
            voidfraction.boundaryField()[patchi]
           *(U.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi]);
    }
}

// fixedFluxPressure patches (the distributor) get the gradient that gives
// their flux U_b . S; it is the volume-averaged flux where eps_b = 1 there.
constrainPressure(p, U, phiHbyA, DpEps);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(DpEps, p) == fvc::div(phiHbyA) + fvc::ddt(voidfraction)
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
