/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::dragModels::Gidaspow

Description
    Gidaspow (1994): Ergun below voidage 0.8, Wen-Yu above; its dense branch
    gives Ergun's packed-bed pressure drop exactly in model A (SPEC V4).

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_dragModels_Gidaspow_H
#define demCoupling_dragModels_Gidaspow_H

#include "dragModel.H"

namespace Foam
{
namespace demCoupling
{
namespace dragModels
{

class Gidaspow
:
    public dragModel
{
public:

    TypeName("Gidaspow");

    Gidaspow(const dictionary& dict, const cfddem::drag::Fluid& fluid)
    :
        dragModel(dict, fluid)
    {}

    scalar coefficient
    (
        const scalar diameter,
        const scalar voidage,
        const scalar slip
    ) const override
    {
        return cfddem::drag::gidaspowCoefficient(fluid_, diameter, voidage, slip);
    }
};

} // End namespace dragModels
} // End namespace demCoupling
} // End namespace Foam

#endif
