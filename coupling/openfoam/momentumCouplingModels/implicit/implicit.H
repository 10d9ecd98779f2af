/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::momentumCouplings::implicit

Description
    CFDEM's implicit coupling. The DEM gets K and the cell's gas velocity u
    and applies K (u - v) with the particle's current v at every DEM step;
    the gas takes the drag semi-implicitly,
        -Ksl U + Ksl Us   (fvm::Sp on U),
    plus, explicitly, the difference between the drag the particles were
    given in the last DEM interval and what the gas took for it in its
    previous step (v changes over the interval), so that the cumulative
    exchange balances to round-off.

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_momentumCouplings_implicit_H
#define demCoupling_momentumCouplings_implicit_H

#include "momentumCoupling.H"

namespace Foam
{
namespace demCoupling
{
namespace momentumCouplings
{

class implicit
:
    public momentumCoupling
{
public:

    TypeName("implicit");

    explicit implicit(const dictionary& dict)
    :
        momentumCoupling(dict)
    {}

    void particleDrag
    (
        const scalar K,
        const vector& u,
        const vector&,
        scalar& demK,
        vector& demUf,
        vector& demExplicit
    ) const override
    {
        demK = K;
        demUf = u;
        demExplicit = Zero;
    }

    tmp<volScalarField> implicitCoefficient
    (
        const couplingFields& fields
    ) const override;

    tmp<volVectorField> explicitForce
    (
        const couplingFields& fields
    ) const override;

    tmp<volVectorField> gasTaken
    (
        const couplingFields& fields,
        const volVectorField& U
    ) const override;

    tmp<volVectorField> pending
    (
        const couplingFields& fields,
        const volVectorField& U
    ) const override;
};

} // End namespace momentumCouplings
} // End namespace demCoupling
} // End namespace Foam

#endif
