/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::momentumCouplings::explicit

Description
    Explicit coupling: each particle's drag K (u - v), evaluated once per
    coupling interval, is a constant force over the DEM interval, and the gas
    takes exactly the sum of those forces per cell as an explicit source.
    Stable only while Ksl dt stays small (dilute regions, small steps).

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_momentumCouplings_explicit_H
#define demCoupling_momentumCouplings_explicit_H

#include "momentumCoupling.H"

namespace Foam
{
namespace demCoupling
{
namespace momentumCouplings
{

// "explicit" is a C++ keyword: the class is explicitDrag, its TypeName explicit
class explicitDrag
:
    public momentumCoupling
{
public:

    TypeName("explicit");

    explicit explicitDrag(const dictionary& dict)
    :
        momentumCoupling(dict)
    {}

    void particleDrag
    (
        const scalar K,
        const vector& u,
        const vector& v,
        scalar& demK,
        vector& demUf,
        vector& demExplicit
    ) const override
    {
        demK = 0;
        demUf = Zero;
        demExplicit = K*(u - v);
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
