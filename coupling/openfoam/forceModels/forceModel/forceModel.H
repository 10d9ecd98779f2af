/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::forceModel

Description
    Run-time selectable force of the gas stress field on a particle, other
    than drag (SPEC section 3: in model A the particle feels -V_p grad p).
    The gas does not lose these as interphase momentum: in model A its own
    equation carries -eps grad p and div(eps tau).

    \verbatim
        forceModels     (pressureGradient);
    \endverbatim

SourceFiles
    forceModel.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_forceModel_H
#define demCoupling_forceModel_H

#include "volFields.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace demCoupling
{

class forceModel
{
public:

    TypeName("forceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        forceModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit forceModel(const dictionary&) {}

    //- Select the model called name
    static autoPtr<forceModel> New(const dictionary& dict, const word& name);

    virtual ~forceModel() = default;

    //- Evaluate the cell field once per coupling interval, from the
    //  kinematic pressure p, gas velocity U, density rho and viscosity nu
    virtual void update
    (
        const volVectorField& U,
        const volScalarField& p,
        const dimensionedScalar& rho,
        const dimensionedScalar& nu
    ) = 0;

    //- Force (N) on a particle of volume Vp whose centre is in celli
    virtual vector force(const label celli, const scalar Vp) const = 0;
};

} // End namespace demCoupling
} // End namespace Foam

#endif
