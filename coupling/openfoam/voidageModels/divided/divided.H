/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::voidageModels::divided

Description
    SPEC Eq. 6: each particle's volume shared among the cells it overlaps.
    alpha_i is the fraction of the particle's quadrature points
    (cfddem::SphereQuadrature: nShells equal-volume shells x nDirections)
    that lie in the cell. A sphere wholly inside its centre cell (every face
    plane at least a radius away) skips the points: most particles, when the
    cells are a few diameters wide.

    \verbatim
        voidageModel    divided;
        dividedCoeffs
        {
            nShells      3;     // optional, default 3
            nDirections  10;    // optional, default 10 (30 points)
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_voidageModels_divided_H
#define demCoupling_voidageModels_divided_H

#include "voidageModel.H"
#include "meshSearch.H"
#include "cfddem/sphereQuadrature.h"

namespace Foam
{
namespace demCoupling
{
namespace voidageModels
{

class divided
:
    public voidageModel
{
    const cfddem::SphereQuadrature quadrature_;

    const meshSearch search_;

    //- Whether the sphere lies inside the (convex) cell
    bool sphereInCell(const point& c, const scalar r, const label celli) const;

    //- Local cell of point p, searched from cell seed (-1: outside)
    label findCell(const point& p, const label seed) const;

public:

    TypeName("divided");

    divided(const dictionary& dict, const fvMesh& mesh);

    void addParticle
    (
        const point& centre,
        const scalar radius,
        const label centreCell,
        scalarField& solidVolume
    ) const override;
};

} // End namespace voidageModels
} // End namespace demCoupling
} // End namespace Foam

#endif
