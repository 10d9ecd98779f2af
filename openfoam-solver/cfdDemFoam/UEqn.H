// Volume-averaged momentum (SPEC section 3), per unit gas density; the
// continuity terms Sp(ddt(eps) + div(phi)) keep U bounded while continuity
// converges within the step (as in CFDEM's cfdemSolverPiso).
tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(voidfraction, U) - fvm::Sp(fvc::ddt(voidfraction), U)
  + fvm::div(phi, U) - fvm::Sp(fvc::div(phi), U)
  - fvm::laplacian(voidfraction*nu, U)
  - fvc::div(voidfraction*nu*dev2(T(fvc::grad(U))))
 ==
    cloud.dragSource(U)
  + voidfraction*g
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

// Model A: the gas feels -eps grad p; model B: -grad p
const volScalarField pressureWeight(cloud.pressureWeight());

if (pimple.momentumPredictor())
{
    solve(UEqn == -pressureWeight*fvc::grad(p));
}
