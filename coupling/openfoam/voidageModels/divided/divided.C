/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "divided.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace demCoupling
{
namespace voidageModels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidageModel, divided, dictionary);
}
}
}

namespace
{

int positiveCount(const Foam::dictionary& coeffs, const Foam::word& key)
{
    const Foam::label n = coeffs.getOrDefault<Foam::label>(key, key == "nShells" ? 4 : 16);
    if (n < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << key << " is " << n << "; it must be >= 1"
            << Foam::exit(Foam::FatalIOError);
    }
    return int(n);
}

}

Foam::demCoupling::voidageModels::divided::divided
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    voidageModel(dict, mesh),
    quadrature_
    (
        positiveCount(dict.subOrEmptyDict("dividedCoeffs"), "nShells"),
        positiveCount(dict.subOrEmptyDict("dividedCoeffs"), "nDirections")
    ),
    search_(mesh, polyMesh::FACE_PLANES),
    inverseFaceArea_(1/mag(mesh.faceAreas()))
{
    Info<< "    divided voidage: " << label(quadrature_.size())
        << " points per particle" << endl;
}

Foam::scalar Foam::demCoupling::voidageModels::divided::distanceOutside
(
    const point& p,
    const label celli,
    label& face
) const
{
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();
    scalar largest = -GREAT;
    for (const label facei : mesh_.cells()[celli])
    {
        // S_f points out of the owner
        const scalar d =
            (own[facei] == celli ? 1 : -1)
           *((p - Cf[facei]) & Sf[facei])*inverseFaceArea_[facei];
        if (d > largest)
        {
            largest = d;
            face = facei;
        }
    }
    return largest;
}

Foam::label Foam::demCoupling::voidageModels::divided::findCell
(
    const point& p,
    const label seed
) const
{
    if (seed < 0)
    {
        // A particle centred on another processor
        return search_.findCell(p, -1, true);
    }
    // Across the face the point lies farthest beyond: a few steps on the
    // hexahedral meshes of beds (a point is at most a radius from its centre)
    label celli = seed;
    for (int step = 0; step < 8; step++)
    {
        label facei = -1;
        if (distanceOutside(p, celli, facei) <= 0)
        {
            return celli;
        }
        if (!mesh_.isInternalFace(facei))
        {
            return -1;
        }
        const label own = mesh_.faceOwner()[facei];
        celli = own == celli ? mesh_.faceNeighbour()[facei] : own;
    }
    return search_.findCell(p, seed, true);
}

void Foam::demCoupling::voidageModels::divided::addParticle
(
    const point& centre,
    const scalar radius,
    const label centreCell,
    scalarField& solidVolume
) const
{
    const scalar volume = 4.0/3.0*constant::mathematical::pi*pow3(radius);
    if (centreCell >= 0)
    {
        // Which face planes of the centre cell the sphere reaches past. The
        // sliver beyond a wall is no gas volume: walls count as not reached.
        const vectorField& Sf = mesh_.faceAreas();
        const vectorField& Cf = mesh_.faceCentres();
        const labelList& own = mesh_.faceOwner();
        const polyBoundaryMesh& patches = mesh_.boundaryMesh();
        label cutFace = -1;
        scalar cutDistance = 0;
        bool severalCuts = false;
        for (const label facei : mesh_.cells()[centreCell])
        {
            const scalar d =
                (own[facei] == centreCell ? 1 : -1)
               *((centre - Cf[facei]) & Sf[facei])*inverseFaceArea_[facei];
            if (d <= -radius)
            {
                continue;
            }
            if (!mesh_.isInternalFace(facei))
            {
                if (!patches[patches.whichPatch(facei)].coupled())
                {
                    continue;
                }
                // beyond a processor face: the points share it consistently
                // with the rank on the other side
                severalCuts = true;
                break;
            }
            if (cutFace >= 0)
            {
                severalCuts = true;
                break;
            }
            cutFace = facei;
            cutDistance = d;
        }
        if (cutFace < 0)
        {
            solidVolume[centreCell] += volume;
            return;
        }
        if (!severalCuts)
        {
            // One plane cuts the sphere: the exact cap goes to the neighbour
            const scalar beyond = cfddem::sphereCapFraction(-cutDistance/radius);
            const label nbr =
                own[cutFace] == centreCell
              ? mesh_.faceNeighbour()[cutFace]
              : own[cutFace];
            solidVolume[centreCell] += (1 - beyond)*volume;
            solidVolume[nbr] += beyond*volume;
            return;
        }
    }
    // Cells' corners, processor faces, or a particle centred on another
    // processor: the quadrature points. Points beyond the local mesh belong
    // to another processor (which received this particle too) or to a wall.
    const scalar share = volume*quadrature_.weight();
    for (const auto& u : quadrature_.unitPoints())
    {
        const point p = centre + radius*vector(u[0], u[1], u[2]);
        const label celli = findCell(p, centreCell);
        if (celli >= 0)
        {
            solidVolume[celli] += share;
        }
    }
}
