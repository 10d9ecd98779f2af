/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::voidageModel

Description
    Run-time selectable share of a particle's volume among the cells of the
    local mesh (SPEC Eq. 6: eps = 1 - (1/V_c) sum_i alpha_i V_p,i).

    Selected in constant/couplingProperties:
    \verbatim
        voidageModel    divided;    // or centre
        dividedCoeffs   { nShells 4; nDirections 16; }
    \endverbatim

    A model is called for every particle whose sphere may reach a local cell,
    including particles whose centre lies in another processor's cells
    (centreCell = -1); it adds only to local cells.

SourceFiles
    voidageModel.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_voidageModel_H
#define demCoupling_voidageModel_H

#include "fvMesh.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace demCoupling
{

class voidageModel
{
protected:

        const fvMesh& mesh_;

public:

    TypeName("voidageModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        voidageModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    voidageModel(const dictionary& dict, const fvMesh& mesh);

    //- Select the model named by the keyword voidageModel of dict
    static autoPtr<voidageModel> New
    (
        const dictionary& dict,
        const fvMesh& mesh
    );

    virtual ~voidageModel() = default;

    //- Add the particle's volume (m^3) to solidVolume of the local cells
    //  it overlaps; centreCell is the local cell of its centre or -1
    virtual void addParticle
    (
        const point& centre,
        const scalar radius,
        const label centreCell,
        scalarField& solidVolume
    ) const = 0;
};

} // End namespace demCoupling
} // End namespace Foam

#endif
