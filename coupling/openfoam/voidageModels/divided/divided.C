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
    localBounds_(mesh.points(), false),
    visitorSeed_(0),
    inverseFaceArea_(1/mag(mesh.faceAreas()))
{
    Info<< "    divided voidage: " << label(quadrature_.size())
        << " points per particle" << endl;
}

Foam::vector Foam::demCoupling::voidageModels::divided::outwardNormal
(
    const label facei,
    const label celli
) const
{
    // S_f points out of the owner
    return
        (mesh_.faceOwner()[facei] == celli ? 1 : -1)
       *mesh_.faceAreas()[facei]*inverseFaceArea_[facei];
}

Foam::scalar Foam::demCoupling::voidageModels::divided::distanceOutside
(
    const point& p,
    const label celli,
    label& face
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    scalar largest = -GREAT;
    for (const label facei : mesh_.cells()[celli])
    {
        const scalar d = (p - Cf[facei]) & outwardNormal(facei, celli);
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

bool Foam::demCoupling::voidageModels::divided::isWall(const label facei) const
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    return !mesh_.isInternalFace(facei) && !patches[patches.whichPatch(facei)].coupled();
}

bool Foam::demCoupling::voidageModels::divided::addCapBeyondProcessorFace
(
    const point& centre,
    const scalar radius,
    const scalar volume,
    const label celli,
    scalarField& solidVolume
) const
{
    // The visitor's side of the centre rank's single-cut case: the centre lies
    // beyond one face of celli, a processor face, within a radius, and the
    // sphere crosses no other face of celli (on the slab's hex mesh, then no
    // other face of the centre's cell either): celli gets the cap, exactly
    // what the serial run gives it
    const vectorField& Cf = mesh_.faceCentres();
    label crossed = -1;
    scalar depth = 0;
    for (const label facei : mesh_.cells()[celli])
    {
        if (isWall(facei))
        {
            continue;  // skipped as on the centre's side
        }
        const scalar d = (centre - Cf[facei]) & outwardNormal(facei, celli);
        if (d > 0)
        {
            if (crossed >= 0) return false;
            crossed = facei;
            depth = d;
        }
        else if (d > -radius)
        {
            return false;
        }
    }
    if (crossed < 0 || depth >= radius || mesh_.isInternalFace(crossed))
    {
        return false;
    }
    solidVolume[celli] += cfddem::sphereCapFraction(depth/radius)*volume;
    return true;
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
    const scalar share = volume*quadrature_.weight();
    if (centreCell >= 0)
    {
        // The face planes of the centre cell the sphere reaches past, internal
        // and processor faces. The sliver beyond a wall is no gas volume:
        // walls count as not reached.
        const vectorField& Cf = mesh_.faceCentres();
        const labelList& own = mesh_.faceOwner();
        const labelList& nei = mesh_.faceNeighbour();
        const labelList& faces = mesh_.cells()[centreCell];
        constexpr int maxCuts = 6;
        FixedList<vector, maxCuts> normal;     // unit, out of the centre cell
        FixedList<scalar, maxCuts> distance;   // of the centre beyond the plane
        FixedList<label, maxCuts> beyondCell;  // the neighbour across it
        int nCuts = 0;
        bool processorFace = false;
        for (const label facei : faces)
        {
            const vector n = outwardNormal(facei, centreCell);
            const scalar d = (centre - Cf[facei]) & n;
            if (d <= -radius)
            {
                continue;
            }
            if (isWall(facei))
            {
                continue;  // the sphere stays on this side
            }
            const bool internal = mesh_.isInternalFace(facei);
            processorFace = processorFace || !internal;
            if (nCuts < maxCuts)
            {
                normal[nCuts] = n;
                distance[nCuts] = d;
                beyondCell[nCuts] =
                    !internal ? -1 : own[facei] == centreCell ? nei[facei] : own[facei];
                nCuts++;
            }
        }
        if (processorFace && nCuts == 1)
        {
            // One plane cuts the sphere, a processor face: the exact cap, as
            // in serial; the rank beyond adds it (visitor branch below)
            const scalar beyond = cfddem::sphereCapFraction(-distance[0]/radius);
            solidVolume[centreCell] += (1 - beyond)*volume;
            return;
        }
        if (!processorFace)
        {
            if (nCuts == 0)
            {
                solidVolume[centreCell] += volume;
                return;
            }
            if (nCuts == 1)
            {
                // One plane cuts the sphere: the exact cap goes to the neighbour
                const scalar beyond = cfddem::sphereCapFraction(-distance[0]/radius);
                solidVolume[centreCell] += (1 - beyond)*volume;
                solidVolume[beyondCell[0]] += beyond*volume;
                return;
            }
            // A cell edge or corner: each quadrature point against the cutting
            // planes only; past one it is in that neighbour, past several in a
            // diagonal neighbour found by walking from the first.
            for (const auto& u : quadrature_.unitPoints())
            {
                const vector offset(radius*vector(u[0], u[1], u[2]));
                int first = -1, nBeyond = 0;
                for (int k = 0; k < nCuts; k++)
                {
                    if (distance[k] + (offset & normal[k]) > 0)
                    {
                        if (first < 0) first = k;
                        nBeyond++;
                    }
                }
                const label celli =
                    nBeyond == 0 ? centreCell
                  : nBeyond == 1 ? beyondCell[first]
                  : findCell(centre + offset, beyondCell[first]);
                if (celli >= 0)
                {
                    solidVolume[celli] += share;
                }
            }
            return;
        }
    }
    // Processor faces, or a particle centred on another processor: each
    // quadrature point located in the local mesh. Points beyond it belong to
    // another processor (which received this particle too) or to a wall. A
    // visitor's walks start from the local cell of its centre clamped into
    // this rank's bounds (box-shaped subdomains), walked to from the last
    // visitor's (visitors come in DEM order, neighbours mostly): octree
    // searches cost hundreds of cell tests on the slab meshes of beds.
    label seed = centreCell;
    if (seed < 0 && mesh_.nCells() > 0)
    {
        const vector inset(1e-6*localBounds_.span());
        const point inside
        (
            min(max(centre, localBounds_.min() + inset), localBounds_.max() - inset)
        );
        seed = search_.findCell(inside, min(visitorSeed_, mesh_.nCells() - 1), false);
        if (seed < 0)
        {
            seed = search_.findCell(inside, -1, true);
        }
        visitorSeed_ = max(seed, 0);
        if (seed >= 0 && addCapBeyondProcessorFace(centre, radius, volume, seed, solidVolume))
        {
            return;
        }
    }
    for (const auto& u : quadrature_.unitPoints())
    {
        const point p = centre + radius*vector(u[0], u[1], u[2]);
        const label celli = findCell(p, seed);
        if (celli >= 0)
        {
            solidVolume[celli] += share;
            seed = celli;
        }
    }
}
