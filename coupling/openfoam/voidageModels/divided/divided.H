/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::voidageModels::divided

Description
    SPEC Eq. 6: each particle's volume shared among the cells it overlaps.
    - A sphere wholly inside its centre cell (every face plane at least a
      radius away) gives it all its volume.
    - A sphere cut by one face plane of its cell gives the neighbour across
      that face the exact cap volume (cfddem::sphereCapFraction), a processor
      face too: the rank beyond adds the cap itself, so that a parallel run's
      voidage is the serial one (a band cut through a bed, split by quadrature
      points there, moved the first step's pressure drop by 1.4e-3).
    - Otherwise (cell corners, and where they meet processor faces) alpha_i is
      the fraction of its quadrature points (cfddem::SphereQuadrature: nShells
      equal-volume shells x nDirections) that lie in the cell.
    The sliver of a particle overlapping a wall is not counted as gas. The
    cap rule assumes the neighbour's side faces continue the cell's (the
    structured hexahedral meshes of beds).

    \verbatim
        voidageModel    divided;
        dividedCoeffs
        {
            nShells      4;     // optional, default 4
            nDirections  16;    // optional, default 16 (64 points)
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

    //- This rank's mesh bounds (not the global polyMesh::bounds())
    const boundBox localBounds_;

    //- Cell of the last visiting particle: the start of the next one's walk
    mutable label visitorSeed_;

    //- 1/|S_f| of every face, for signed distances to face planes
    const scalarField inverseFaceArea_;

    //- Unit normal of face facei out of cell celli
    vector outwardNormal(const label facei, const label celli) const;

    //- Largest signed distance of p beyond the face planes of (convex)
    //  celli, <= 0 inside; face is the face of that largest distance
    scalar distanceOutside(const point& p, const label celli, label& face) const;

    //- Local cell of point p, walked across faces from the cell seed
    //  (-1: beyond the local mesh: another processor's cells or a wall)
    label findCell(const point& p, const label seed) const;

    //- A boundary face that is not a processor face
    bool isWall(const label facei) const;

    //- A visitor cut from its centre's cell by one processor face only: adds
    //  the exact cap to celli, as the serial run does; false otherwise
    bool addCapBeyondProcessorFace
    (
        const point& centre,
        const scalar radius,
        const scalar volume,
        const label celli,
        scalarField& solidVolume
    ) const;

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
