/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::dragModels::DiFelice

Description
    Di Felice (1994), SPEC section 4: the default law of the paper.
    C_d = (0.63 + 4.8 Re^-1/2)^2, voidage exponent chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2).

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_dragModels_DiFelice_H
#define demCoupling_dragModels_DiFelice_H

#include "dragModel.H"

namespace Foam
{
namespace demCoupling
{
namespace dragModels
{

class DiFelice
:
    public dragModel
{
public:

    TypeName("DiFelice");

    DiFelice(const dictionary& dict, const cfddem::drag::Fluid& fluid)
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
        return cfddem::drag::diFeliceCoefficient(fluid_, diameter, voidage, slip);
    }
};

} // End namespace dragModels
} // End namespace demCoupling
} // End namespace Foam

#endif
