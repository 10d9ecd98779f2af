/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::momentumCoupling

Description
    Run-time selectable exchange of drag momentum between the phases
    (SPEC section 4, Eq. 5): what the DEM applies to each particle, and the
    matching source in the gas momentum equation.

    \verbatim
        momentumCoupling    implicit;   // or explicit
    \endverbatim

    Both keep the balance of SPEC section 4 to round-off: the gas takes in
    each step the drag the particles are given over the next DEM interval
    (the "pending" drag), corrected by what they were actually given.

SourceFiles
    momentumCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_momentumCoupling_H
#define demCoupling_momentumCoupling_H

#include "couplingFields.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace demCoupling
{

class momentumCoupling
{
public:

    TypeName("momentumCoupling");

    declareRunTimeSelectionTable
    (
        autoPtr,
        momentumCoupling,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit momentumCoupling(const dictionary&) {}

    //- Select the model named by the keyword momentumCoupling of dict
    static autoPtr<momentumCoupling> New(const dictionary& dict);

    virtual ~momentumCoupling() = default;

    //- What the DEM gets for a particle of drag coefficient K (N s/m) and
    //  velocity v in gas velocity u: demK, demUf and demExplicit of
    //  fix cfd/drag/implicit (applied as demK (demUf - v) + demExplicit)
    virtual void particleDrag
    (
        const scalar K,
        const vector& u,
        const vector& v,
        scalar& demK,
        vector& demUf,
        vector& demExplicit
    ) const = 0;

    //- The drag on the gas (per unit density) is -c U + f: the implicit
    //  coefficient c [1/s] ...
    virtual tmp<volScalarField> implicitCoefficient
    (
        const couplingFields& fields
    ) const = 0;

    //- ... and the explicit part f [m/s^2]
    virtual tmp<volVectorField> explicitForce
    (
        const couplingFields& fields
    ) const = 0;

    //- After the gas solve: the drag the gas gave up in this step [m/s^2]
    virtual tmp<volVectorField> gasTaken
    (
        const couplingFields& fields,
        const volVectorField& U
    ) const = 0;

    //- After the gas solve: the part of it the DEM delivers next [m/s^2]
    virtual tmp<volVectorField> pending
    (
        const couplingFields& fields,
        const volVectorField& U
    ) const = 0;
};

} // End namespace demCoupling
} // End namespace Foam

#endif
