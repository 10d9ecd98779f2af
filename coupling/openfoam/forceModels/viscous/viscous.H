/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::forceModels::viscous

Description
    V_p div(tau), tau = rho nu (grad U + grad U^T - 2/3 div U I), the viscous
    stress of the gas in the particle's cell (CFDEM's viscForce). Small for
    the paper's beds; optional.

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_forceModels_viscous_H
#define demCoupling_forceModels_viscous_H

#include "forceModel.H"

namespace Foam
{
namespace demCoupling
{
namespace forceModels
{

class viscous
:
    public forceModel
{
    //- div(tau) (N/m^3) of the last update
    vectorField divTau_;

public:

    TypeName("viscous");

    explicit viscous(const dictionary& dict)
    :
        forceModel(dict)
    {}

    void update
    (
        const volVectorField& U,
        const volScalarField& p,
        const dimensionedScalar& rho,
        const dimensionedScalar& nu
    ) override;

    vector force(const label celli, const scalar Vp) const override
    {
        return Vp*divTau_[celli];
    }
};

} // End namespace forceModels
} // End namespace demCoupling
} // End namespace Foam

#endif
