// Volume-averaged momentum (SPEC section 3), per unit gas density; the
// continuity terms Sp(ddt(eps) + div(phi)) keep U bounded while continuity
// converges within the step (as in CFDEM's cfdemSolverPiso). The gas feels
// the whole -grad p and the reaction of every force the particles get from
// it (cloud.momentumSource: drag, and in model A the -V_p grad p, whose
// reaction (1 - eps) grad p turns -grad p into the paper's -eps grad p with
// the particles' own discretisation, so that the phases' forces balance).
tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(voidfraction, U) - fvm::Sp(fvc::ddt(voidfraction), U)
  + fvm::div(phi, U) - fvm::Sp(fvc::div(phi), U)
  - fvm::laplacian(voidfraction*nu, U)
  - fvc::div(voidfraction*nu*dev2(T(fvc::grad(U))))
 ==
    cloud.momentumSource(U)
  + voidfraction*g
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

if (pimple.momentumPredictor())
{
    solve(UEqn == -fvc::grad(p));
}
