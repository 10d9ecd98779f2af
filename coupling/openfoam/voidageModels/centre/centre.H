/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::voidageModels::centre

Description
    The whole particle volume goes to the cell of its centre: the simplest
    voidage, noisy when particles are not small against the cells.

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_voidageModels_centre_H
#define demCoupling_voidageModels_centre_H

#include "voidageModel.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace demCoupling
{
namespace voidageModels
{

class centre
:
    public voidageModel
{
public:

    TypeName("centre");

    centre(const dictionary& dict, const fvMesh& mesh)
    :
        voidageModel(dict, mesh)
    {}

    void addParticle
    (
        const point&,
        const scalar radius,
        const label centreCell,
        scalarField& solidVolume
    ) const override
    {
        if (centreCell >= 0)
        {
            solidVolume[centreCell] +=
                4.0/3.0*constant::mathematical::pi*pow3(radius);
        }
    }
};

} // End namespace voidageModels
} // End namespace demCoupling
} // End namespace Foam

#endif
