/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Application
    testVoidageModels

Description
    Checks the voidage models of libdemCoupling (SPEC Eq. 6) on a mesh of
    1 mm cubes (case/), against exact volumes:
      - centre: the whole volume in the centre's cell;
      - divided, a sphere inside one cell: all of it there;
      - divided, a sphere cut by one face: the exact cap beyond it;
      - divided, a sphere on a cell edge: the volume kept, each quarter
        within the 64-point quadrature's accuracy (10 %; about 6 % seen);
      - divided, a sphere overlapping a wall: all of it in its cell (the
        sliver beyond the wall is kept there), also when a face cuts it.
    Prints PASS/FAIL per check; exits 1 on any failure.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "voidageModel.H"
#include "exitOnFailures.H"

namespace
{

int failures = 0;

void check(const char* what, const scalar measured, const scalar expected, const scalar tol)
{
    const bool ok = mag(measured - expected) <= tol*mag(expected) + VSMALL;
    Info<< (ok ? "PASS " : "FAIL ") << what << ": " << measured
        << " expected " << expected << " (rel tol " << tol << ")" << endl;
    if (!ok) failures++;
}

scalarField share
(
    const demCoupling::voidageModel& model,
    const fvMesh& mesh,
    const point& c,
    const scalar r
)
{
    scalarField solid(mesh.nCells(), Zero);
    model.addParticle(c, r, mesh.findCell(c), solid);
    return solid;
}

}

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar r = 0.29e-3;
    const scalar V = 4.0/3.0*constant::mathematical::pi*pow3(r);
    // The cap beyond a plane at distance d from the centre, of height h = r - d:
    // pi h^2 (3 r - h) / 3 (written here, not the coupling's cfddem::sphereCapFraction
    // that divided uses)
    const auto capBeyond = [r](const scalar d)
    {
        const scalar h = r - d;
        return constant::mathematical::pi*h*h*(3*r - h)/3;
    };
    dictionary centreDict, dividedDict;
    centreDict.add("voidageModel", "centre");
    dividedDict.add("voidageModel", "divided");
    const autoPtr<demCoupling::voidageModel> centre(demCoupling::voidageModel::New(centreDict, mesh));
    const autoPtr<demCoupling::voidageModel> divided(demCoupling::voidageModel::New(dividedDict, mesh));

    // A sphere near a corner of cell (1,1,1) but cut by its x face only
    const point nearFace(2e-3 - 0.1e-3, 1.5e-3, 1.5e-3);
    {
        const scalarField s(share(centre(), mesh, nearFace, r));
        check("centre: whole volume in the centre's cell", s[mesh.findCell(nearFace)], V, 1e-12);
        check("centre: total", sum(s), V, 1e-12);
    }
    {
        const point inside(1.5e-3, 1.5e-3, 1.5e-3);
        const scalarField s(share(divided(), mesh, inside, r));
        check("divided: sphere inside a cell", s[mesh.findCell(inside)], V, 1e-12);
    }
    {
        const scalarField s(share(divided(), mesh, nearFace, r));
        const scalar capVolume = capBeyond(0.1e-3);
        const label beyond = mesh.findCell(nearFace + vector(0.2e-3, 0, 0));
        check("divided: exact cap beyond one face", s[beyond], capVolume, 1e-12);
        check("divided: the rest in the centre's cell", s[mesh.findCell(nearFace)], V - capVolume, 1e-12);
        check("divided: total (one face)", sum(s), V, 1e-12);
    }
    {
        // centred on the edge x = y = 2 mm: four equal quarters
        const point edge(2e-3 - 1e-9, 2e-3 - 1e-9, 1.5e-3);
        const scalarField s(share(divided(), mesh, edge, r));
        check("divided: total (edge)", sum(s), V, 1e-12);
        check("divided: quarter at the edge", s[mesh.findCell(edge)], 0.25*V, 0.1);
        check("divided: opposite quarter", s[mesh.findCell(edge + vector(1e-4, 1e-4, 0))], 0.25*V, 0.1);
    }
    {
        // touching the wall x = 0 with a 10 um overlap: the sliver beyond it is no gas
        // volume, so the whole sphere counts in its cell
        const point wall(r - 10e-6, 1.5e-3, 1.5e-3);
        const scalarField s(share(divided(), mesh, wall, r));
        check("divided: sphere overlapping a wall, total", sum(s), V, 1e-12);
        check("divided: sphere overlapping a wall, all in its cell", s[mesh.findCell(wall)], V, 1e-12);
    }
    {
        // at the wall x = 0 and cut by the internal face y = 2 mm: the wall is no
        // cut, so the exact cap goes across the face and the wall's sliver stays
        // with the rest in the centre's cell
        const point wallAndFace(r - 10e-6, 2e-3 - 0.1e-3, 1.5e-3);
        const scalarField s(share(divided(), mesh, wallAndFace, r));
        const scalar capVolume = capBeyond(0.1e-3);
        const label beyond = mesh.findCell(wallAndFace + vector(0, 0.2e-3, 0));
        check("divided: at a wall, the exact cap beyond the face", s[beyond], capVolume, 1e-12);
        check("divided: at a wall, the rest in the centre's cell", s[mesh.findCell(wallAndFace)], V - capVolume, 1e-12);
    }

    exitOnFailures(failures);
    return 0;
}
