/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::dragModel

Description
    Run-time selectable fluid-particle drag law, as a per-particle implicit
    coefficient K (N s/m): the drag on one particle is K (u - v), with u the
    fluid velocity and voidage of the cell it is in (Feng et al., SPEC section 4).
    The implicit coupling hands K and u to the DEM, which applies K (u - v)
    with the particle's current v at every DEM step.

    Selected in constant/couplingProperties:
    \verbatim
        dragModel   DiFelice;       // or Gidaspow
    \endverbatim

    Each law is one class in its own folder; the formulas are the plain C++ of
    coupling/core (cfddem/drag.h), shared with the unit tests.

SourceFiles
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_dragModel_H
#define demCoupling_dragModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "cfddem/drag.h"

namespace Foam
{
namespace demCoupling
{

class dragModel
{
protected:

        //- Gas density (kg/m^3) and dynamic viscosity (Pa s)
        const cfddem::drag::Fluid fluid_;

public:

    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        dragModel,
        dictionary,
        (const dictionary& dict, const cfddem::drag::Fluid& fluid),
        (dict, fluid)
    );

    dragModel(const dictionary& dict, const cfddem::drag::Fluid& fluid);

    //- Select the law named by the keyword dragModel of dict
    static autoPtr<dragModel> New
    (
        const dictionary& dict,
        const cfddem::drag::Fluid& fluid
    );

    virtual ~dragModel() = default;

    //- K (N s/m) of one particle of this diameter (m) in a cell of this
    //  voidage, at slip speed |u - v| (m/s)
    virtual scalar coefficient
    (
        const scalar diameter,
        const scalar voidage,
        const scalar slip
    ) const = 0;
};

} // End namespace demCoupling
} // End namespace Foam

#endif
