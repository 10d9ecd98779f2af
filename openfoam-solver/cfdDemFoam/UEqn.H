// Volume-averaged momentum (SPEC section 3), per unit gas density; the
// continuity terms Sp(ddt(eps) + div(phi)) keep U bounded while continuity
// converges within the step (as in CFDEM's cfdemSolverPiso). The gas feels
// the whole -grad p and the reaction of every force the particles get from
// it: the drag (-Ksl U implicit, the rest explicit) and, in model A, that of
// -V_p grad p, (1 - eps) grad p, which turns -grad p into the paper's
// -eps grad p with the particles' own discretisation.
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

// The explicit forces (particles' reaction, gas weight) act with the pressure
// on the faces (pEqn.H), as buoyancy does in OpenFOAM's buoyant solvers: a
// force that jumps between a bed and free gas is then balanced by the pressure
// at the same faces, with the same 1/A.
const volVectorField bodyForce("bodyForce", cloud.explicitForce() + voidfraction*g);

if (pimple.momentumPredictor())
{
    solve(UEqn == bodyForce - fvc::grad(p));
}
