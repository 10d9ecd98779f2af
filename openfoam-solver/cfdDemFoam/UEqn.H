// Volume-averaged momentum (SPEC section 3), per unit gas density; the
// continuity terms Sp(ddt(eps) + div(phi)) keep U bounded while continuity
// converges within the step (as in CFDEM's cfdemSolverPiso). The gas feels
// the drag (-Ksl U implicit, the rest explicit) and, in model A, the paper's
// -eps grad p (pressureFraction eps; 1 in model B), taken at the faces with
// the pressure (pEqn.H), so that in a packed bed each cell's -eps grad p is
// the drag of its particles. (Before, the gas felt -grad p plus the reaction
// (1 - eps) grad p of the particles' force, an explicit force from the
// cell-centred gradient: next to the distributor and the bed surface that
// gradient averages in the free gas, and the face balance
// eps |snGrad p| = drag + (1 - eps)(|grad p|_cell - |snGrad p|) carried the
// error layers deep: a packed column of 1 mm beads, 6 x 6 cells, came out 6 %
// below Ergun, its second bed layer 12 %; 0.3 % and 3 % now.)
tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(voidfraction, U) - fvm::Sp(fvc::ddt(voidfraction), U)
  + fvm::div(phi, U) - fvm::Sp(fvc::div(phi), U)
  - fvm::laplacian(voidfraction*nu, U)
  - fvc::div(voidfraction*nu*dev2(T(fvc::grad(U))))
  + fvm::Sp(cloud.implicitDrag(), U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

// The explicit forces (the particles' drag, gas weight) act with the pressure
// on the faces (pEqn.H), as buoyancy does in OpenFOAM's buoyant solvers: a
// force that jumps between a bed and free gas is then balanced by the pressure
// at the same faces, with the same 1/A.
const volVectorField bodyForce("bodyForce", cloud.explicitForce() + voidfraction*g);
const volScalarField pressureFraction(cloud.pressureFraction());

if (pimple.momentumPredictor())
{
    solve(UEqn == bodyForce - pressureFraction*fvc::grad(p));
}
