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
    const Foam::label n = coeffs.getOrDefault<Foam::label>(key, key == "nShells" ? 3 : 10);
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
    search_(mesh, polyMesh::FACE_PLANES)
{
    Info<< "    divided voidage: " << label(quadrature_.size())
        << " points per particle" << endl;
}

bool Foam::demCoupling::voidageModels::divided::sphereInCell
(
    const point& c,
    const scalar r,
    const label celli
) const
{
    const labelList& faces = mesh_.cells()[celli];
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();
    for (const label facei : faces)
    {
        // outward normal of the cell at this face
        const vector n = (own[facei] == celli ? 1 : -1)*Sf[facei]/mag(Sf[facei]);
        if (((Cf[facei] - c) & n) < r)
        {
            return false;
        }
    }
    return true;
}

Foam::label Foam::demCoupling::voidageModels::divided::findCell
(
    const point& p,
    const label seed
) const
{
    if (seed >= 0)
    {
        if (mesh_.pointInCell(p, seed, polyMesh::FACE_PLANES))
        {
            return seed;
        }
        for (const label nbr : mesh_.cellCells()[seed])
        {
            if (mesh_.pointInCell(p, nbr, polyMesh::FACE_PLANES))
            {
                return nbr;
            }
        }
    }
    // Beyond the neighbours, or a particle centred on another processor
    return search_.findCell(p, -1, true);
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
    if (centreCell >= 0 && sphereInCell(centre, radius, centreCell))
    {
        solidVolume[centreCell] += volume;
        return;
    }
    // Points outside every local cell belong to another processor (which
    // received this particle too) or lie beyond a wall the particle overlaps.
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
