/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::forceModels::pressureGradient

Description
    -V_p grad p with the gas pressure gradient of the particle's cell
    (SPEC section 3, model A). With the gas weight in the gas equation this
    includes the particle's buoyancy.

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_forceModels_pressureGradient_H
#define demCoupling_forceModels_pressureGradient_H

#include "forceModel.H"

namespace Foam
{
namespace demCoupling
{
namespace forceModels
{

class pressureGradient
:
    public forceModel
{
    //- grad p (Pa/m) of the last update
    vectorField gradP_;

public:

    TypeName("pressureGradient");

    explicit pressureGradient(const dictionary& dict)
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
        return -Vp*gradP_[celli];
    }
};

} // End namespace forceModels
} // End namespace demCoupling
} // End namespace Foam

#endif
