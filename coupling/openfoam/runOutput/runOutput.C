/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "runOutput.H"
#include "cellModel.H"
#include "surfaceFields.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"
#include "globalIndex.H"

#include <algorithm>
#include <cmath>

namespace
{

// The area average of a patch field over every rank's faces of the patch
Foam::scalar areaAverage(const Foam::volScalarField& f, const Foam::label patchi)
{
    using namespace Foam;
    const scalarField& magSf = f.mesh().magSf().boundaryField()[patchi];
    return gSum(f.boundaryField()[patchi]*magSf)/gSum(magSf);
}

// The number of the first multiple of interval after t: the next snapshot's
Foam::label nextMultiple(const Foam::scalar t, const Foam::scalar interval)
{
    return Foam::label(std::floor(t/interval + 0.5)) + 1;
}

std::array<double, 3> array3(const Foam::vector& v)
{
    return {v.x(), v.y(), v.z()};
}

} // namespace


Foam::label Foam::demCoupling::runOutput::patch
(
    const word& key,
    const word& defaultName
) const
{
    const word name(dict_.getOrDefault<word>(key, defaultName));
    const label patchi = U_.mesh().boundaryMesh().findPatchID(name);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(dict_)
            << key << " is " << name << "; the mesh has no such patch (its"
            << " patches: " << U_.mesh().boundaryMesh().names() << ")"
            << exit(FatalIOError);
    }
    return patchi;
}


Foam::scalar Foam::demCoupling::runOutput::analysisScale() const
{
    const scalar scale(dict_.getOrDefault<scalar>("analysisScale", 1));
    if (!(scale > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "analysisScale is " << scale << "; it must be > 0"
            << exit(FatalIOError);
    }
    return scale;
}


Foam::demCoupling::runOutput::runOutput
(
    const demCloud& cloud,
    const volVectorField& U,
    const volScalarField& p,
    const dimensionedScalar& rho,
    const dimensionedScalar& nu
)
:
    cloud_(cloud),
    U_(U),
    p_(p),
    rho_(rho),
    nu_(nu),
    dict_(cloud.dict().subOrEmptyDict("output")),
    enabled_(dict_.getOrDefault<bool>("enabled", true)),
    interval_(0),
    particleInterval_(0),
    nextSnapshot_(0),
    nextParticleSnapshot_(0),
    inletPatch_(-1),
    outletPatch_(-1),
    probeCell_(-1),
    hamaker_(Zero),
    hamakerFrom_(-1),
    superficialVelocity_(0),
    superficialVelocityFrom_(-1),
    startTime_(U.mesh().time().value())
{
    if (!enabled_)
    {
        return;
    }
    const fvMesh& mesh = U.mesh();
    const Time& runTime = mesh.time();
    interval_ = dict_.getOrDefault<scalar>
    (
        "snapshotInterval",
        runTime.controlDict().get<scalar>("writeInterval")
    );
    if (!(interval_ >= runTime.deltaTValue()))
    {
        FatalIOErrorInFunction(dict_)
            << "snapshotInterval is " << interval_ << " s; it must be at least"
            << " the CFD time step " << runTime.deltaTValue() << " s"
            << exit(FatalIOError);
    }
    particleInterval_ =
        dict_.getOrDefault<scalar>("particleSnapshotInterval", interval_);
    const scalar multiple = particleInterval_/interval_;
    if (!(multiple > 0.5) || mag(multiple - std::round(multiple)) > 1e-6*multiple)
    {
        FatalIOErrorInFunction(dict_)
            << "particleSnapshotInterval is " << particleInterval_ << " s; it must"
            << " be a whole multiple of snapshotInterval " << interval_ << " s"
            << " (the particles come with a gas snapshot)"
            << exit(FatalIOError);
    }
    inletPatch_ = patch("inletPatch", "inlet");
    outletPatch_ = patch("outletPatch", "outlet");

    const boundBox bounds(mesh.bounds());
    const scalar distributor(dict_.getOrDefault<scalar>("distributorHeight", 0));
    const scalar scale(analysisScale());
    const point probe
    (
        dict_.getOrDefault<point>
        (
            "probeLocation",
            point(bounds.centre().x(), bounds.centre().y(), distributor + 0.065*scale)
        )
    );
    probeCell_ = mesh.findCell(probe);
    if (returnReduce(probeCell_, maxOp<label>()) < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "probeLocation " << probe << " is outside the mesh " << bounds
            << exit(FatalIOError);
    }

    const fileName caseDir(runTime.rootPath()/runTime.globalCaseName());
    const fileName file(dict_.getOrDefault<fileName>("file", "postProcessing/cfdDem.h5"));
    const fileName path(file.isAbsolute() ? file : caseDir/file);
    if (Pstream::master())
    {
        mkDir(path.path());
    }
    // every rank waits for the folder before the collective create
    returnReduce(label(0), sumOp<label>());
    const std::vector<std::string> series{"time", "pressureDrop", "probeVoidage"};
    try
    {
        if (cloud.resumed())
        {
            // going on from a checkpoint: the file so far, up to its time
            file_.reset
            (
                new cfddem::RunFile
                (
                    MPI_COMM_WORLD, path, series, snapshotStorage(), runTime.value()
                )
            );
            checkResumedFile();
            mapCellsToFile();
            // the Hamaker constants as the file has them, and since when
            double h[4] = {0, 0, 0, -1};
            const char* names[4] = {"hamakerConstant", "hamakerSlot", "hamakerWall", "hamakerFrom"};
            for (int k = 0; k < 4; k++)
            {
                file_->parameter(names[k], h[k]);
            }
            hamaker_ = FixedList<scalar, 3>({h[0], h[1], h[2]});
            hamakerFrom_ = h[3];
            // and the inlet's superficial velocity
            file_->parameter("superficialVelocity", superficialVelocity_);
            file_->parameter("superficialVelocityFrom", superficialVelocityFrom_);
            writeParameters(probe);
            const scalar t = runTime.value();
            nextSnapshot_ = nextMultiple(t, interval_);
            nextParticleSnapshot_ = nextMultiple(t, particleInterval_);
            Info<< "HDF5 output: " << path << " goes on from t = " << t << " s ("
                << label(file_->snapshots()) << " snapshots and "
                << label(file_->seriesRows()) << " series rows kept)" << nl << endl;
            return;
        }
        file_.reset(new cfddem::RunFile(MPI_COMM_WORLD, path, series, snapshotStorage()));
        writeParameters(probe);
        writeMesh();
        writeSnapshot();
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    // what the output will take: the first snapshot as stored, the rest at its rate
    const cfddem::SnapshotSize& size = file_->lastSnapshotSize();
    const scalar MB = 1e6;
    const scalar perSecond =
        size.gas/interval_ + size.particles/particleInterval_;
    Info<< "HDF5 output: " << path << ", probe at " << probe << nl
        << "    gas snapshots every " << interval_ << " s: "
        << size.gas/MB << " MB each (" << size.gasRaw/MB << " MB as float64)"
        << nl
        << "    particle snapshots every " << particleInterval_ << " s: "
        << size.particles/MB << " MB each (" << size.particlesRaw/MB
        << " MB as float64)" << nl
        << "    " << perSecond/MB << " MB per simulated second, "
        << perSecond*(runTime.endTime().value() - runTime.value())/MB
        << " MB to endTime (from this first snapshot; a moving bed's"
        << " compress less)" << nl << endl;
}


Foam::demCoupling::runOutput::~runOutput()
{
    if (!file_)
    {
        return;
    }
    const cfddem::SnapshotSize& all = file_->allSnapshotsSize();
    const scalar MB = 1e6;
    const scalar stored = all.particles + all.gas;
    const scalar raw = all.particlesRaw + all.gasRaw;
    const scalar span = U_.mesh().time().value() - startTime_;
    Info<< "HDF5 output: " << label(all.count) << " snapshots written ("
        << label(file_->snapshots()) << " in the file), "
        << stored/MB << " MB (" << raw/MB << " MB as float64, ratio "
        << (raw > 0 ? stored/raw : 0) << ")";
    if (span > 0)
    {
        Info<< ", " << stored/MB/span << " MB per simulated second";
    }
    Info<< endl;
}


void Foam::demCoupling::runOutput::checkResumedFile() const
{
    const cfddem::RunFile& f = *file_;
    const label nCells = returnReduce(U_.mesh().nCells(), sumOp<label>());
    if (f.cells() != nCells)
    {
        FatalErrorInFunction
            << "the run's HDF5 file holds a mesh of " << label(f.cells())
            << " cells, this mesh has " << nCells << ": not the run it goes on"
            << " with" << exit(FatalError);
    }
    double nParticles = -1;
    f.parameter("nParticles", nParticles);
    if (nParticles != double(cloud_.dem().nGlobal()))
    {
        FatalErrorInFunction
            << "the run's HDF5 file has " << nParticles << " particles, the DEM "
            << label(cloud_.dem().nGlobal()) << ": not the run it goes on with"
            << exit(FatalError);
    }
}


cfddem::SnapshotStorage Foam::demCoupling::runOutput::snapshotStorage() const
{
    cfddem::SnapshotStorage storage;
    storage.deflateLevel =
        dict_.getOrDefault<label>("deflateLevel", storage.deflateLevel);
    const word precision(dict_.getOrDefault<word>("snapshotPrecision", "single"));
    if (precision != "single" && precision != "double")
    {
        FatalIOErrorInFunction(dict_)
            << "snapshotPrecision is " << precision << "; it must be single or"
            << " double" << exit(FatalIOError);
    }
    if (storage.deflateLevel < 0 || storage.deflateLevel > 9)
    {
        FatalIOErrorInFunction(dict_)
            << "deflateLevel is " << storage.deflateLevel << "; it must be 0"
            << " (no compression) to 9" << exit(FatalIOError);
    }
    storage.singlePrecision = precision == "single";
    return storage;
}


void Foam::demCoupling::runOutput::writeParameters(const point& probe)
{
    const fvMesh& mesh = U_.mesh();
    const cfddem::DemEngine& dem = cloud_.dem();
    scalar radiusSum = 0, massSum = 0, volumeSum = 0;
    for (int i = 0; i < dem.nLocal(); i++)
    {
        const scalar r = dem.radius(i);
        radiusSum += r;
        massSum += dem.mass(i);
        volumeSum += 4.0/3.0*constant::mathematical::pi*r*r*r;
    }
    reduce(radiusSum, sumOp<scalar>());
    reduce(massSum, sumOp<scalar>());
    reduce(volumeSum, sumOp<scalar>());
    const scalar n = scalar(dem.nGlobal());

    const dictionary& coupling = cloud_.dict();
    cfddem::RunFile& f = *file_;
    writeHamakerConstants();
    writeSuperficialVelocity();
    // the contact law's friction coefficients (DEM/material.in; Allrun -muSlot, -muWall):
    // bead-bead (types 1 1), beads against the slot faces (1 2) and the side walls (1 3);
    // -1 where the input has no such atom type (0 is a friction coefficient)
    f.setParameter("frictionBeads", dem.pairProperty("coefficientFriction", 1, 1, -1.0));
    f.setParameter("frictionSlot", dem.pairProperty("coefficientFriction", 1, 2, -1.0));
    f.setParameter("frictionWall", dem.pairProperty("coefficientFriction", 1, 3, -1.0));
    // the contact-scale readings (SPEC section 2; DEM/material.in, Allrun -kn, -frictionLimit,
    // -kReal): the beads' normal stiffness (types 1 1; -1 without a linear spring), the
    // Coulomb limit's normal force (cohesion vdw's tangential_reduce: contact or net) and
    // the real stiffness of stiffness-consistent cohesion (0: off)
    f.setParameter("normalStiffness", dem.pairProperty("kn", 1, 1, -1.0));
    f.setParameter
    (
        "frictionLimit",
        std::string(dem.variable("tangentialReduce", "off") == "on" ? "net" : "contact")
    );
    f.setParameter("realStiffness", dem.scalarProperty("realNormalStiffness", 0.0));
    f.setParameter("particleDiameter", n > 0 ? 2*radiusSum/n : 0.0);
    f.setParameter("particleDensity", volumeSum > 0 ? massSum/volumeSum : 0.0);
    f.setParameter("nParticles", n);
    f.setParameter("domainMin", array3(mesh.bounds().min()));
    f.setParameter("domainMax", array3(mesh.bounds().max()));
    f.setParameter("distributorHeight", dict_.getOrDefault<scalar>("distributorHeight", 0));
    f.setParameter("analysisScale", analysisScale());
    f.setParameter("gasDensity", rho_.value());
    f.setParameter("gasViscosity", rho_.value()*nu_.value());
    f.setParameter("cfdTimeStep", mesh.time().deltaTValue());
    f.setParameter("demTimeStep", dem.timestep());
    f.setParameter("snapshotInterval", interval_);
    f.setParameter("particleSnapshotInterval", particleInterval_);
    f.setParameter("dragModel", coupling.get<word>("dragModel"));
    f.setParameter("voidageModel", coupling.get<word>("voidageModel"));
    f.setParameter("momentumCoupling", coupling.get<word>("momentumCoupling"));
    f.setParameter("modelType", cloud_.modelA() ? std::string("A") : std::string("B"));
    f.setParameter("probeLocation", array3(probe));
    f.setParameter("caseName", std::string(mesh.time().globalCaseName()));
    f.setParameter("nProcessors", scalar(Pstream::nProcs()));
}


void Foam::demCoupling::runOutput::writeHamakerConstants()
{
    // the beads' H and the walls' (their atom types as in cases/bubblingBed/DEM/material.in:
    // 2 the slot faces, 3 the side walls, whose H the distributor shares); 0 where the input
    // has no such type or no cohesion. A DEM command of the run (couplingProperties
    // demCommands, Allrun -start fluidized) may change them: the file keeps the latest and,
    // in hamakerFrom, the time since which they act.
    const cfddem::DemEngine& dem = cloud_.dem();
    const FixedList<scalar, 3> hamaker
    ({
        dem.pairProperty("hamakerConstant", 1, 1, 0.0),
        dem.pairProperty("hamakerConstant", 1, 2, 0.0),
        dem.pairProperty("hamakerConstant", 1, 3, 0.0)
    });
    if (hamakerFrom_ >= 0 && hamaker == hamaker_)
    {
        return;
    }
    hamaker_ = hamaker;
    hamakerFrom_ = U_.mesh().time().value();
    cfddem::RunFile& f = *file_;
    f.setParameter("hamakerConstant", hamaker[0]);
    f.setParameter("hamakerSlot", hamaker[1]);
    f.setParameter("hamakerWall", hamaker[2]);
    f.setParameter("hamakerFrom", hamakerFrom_);
}


void Foam::demCoupling::runOutput::writeSuperficialVelocity()
{
    // the superficial velocity entering at the inlet, eps_b U_b . S over its area: the
    // latest, and since when it holds (a gas speed ramped up, Allrun -ramp, changes it)
    const fvMesh& mesh = U_.mesh();
    const label inlet = inletPatch_;
    const scalar Ug =
        -gSum
        (
            cloud_.voidfraction().boundaryField()[inlet]
           *(U_.boundaryField()[inlet] & mesh.Sf().boundaryField()[inlet])
        )/gSum(mesh.magSf().boundaryField()[inlet]);
    // to round-off: the same inlet summed over other ranks (a run resumed on another split)
    // differs in its last bits, and is not a new gas speed
    if
    (
        superficialVelocityFrom_ >= 0
     && mag(Ug - superficialVelocity_) <= 1e-12*max(mag(Ug), SMALL)
    )
    {
        return;
    }
    superficialVelocity_ = Ug;
    superficialVelocityFrom_ = mesh.time().value();
    file_->setParameter("superficialVelocity", Ug);
    file_->setParameter("superficialVelocityFrom", superficialVelocityFrom_);
}


void Foam::demCoupling::runOutput::writeMesh()
{
    const fvMesh& mesh = U_.mesh();
    const cellShapeList& shapes = mesh.cellShapes();
    const cellModel& hex = cellModel::ref(cellModel::HEX);
    std::vector<double> centres, volumes, points;
    std::vector<long long> hexahedra;
    forAll(shapes, celli)
    {
        if (shapes[celli].model() != hex)
        {
            FatalErrorInFunction
                << "cell " << celli << " at " << mesh.C()[celli] << " is a "
                << shapes[celli].model().name() << "; the HDF5 output writes"
                << " hexahedral meshes (set output { enabled false; } in"
                << " constant/couplingProperties for others)" << exit(FatalError);
        }
        const vector& c = mesh.C()[celli];
        centres.insert(centres.end(), {c.x(), c.y(), c.z()});
        volumes.push_back(mesh.V()[celli]);
        for (const label pointi : shapes[celli]) hexahedra.push_back(pointi);
    }
    for (const point& pt : mesh.points())
    {
        points.insert(points.end(), {pt.x(), pt.y(), pt.z()});
    }
    file_->writeMesh(centres, volumes, points, hexahedra);
}


void Foam::demCoupling::runOutput::writeSnapshot()
{
    writeHamakerConstants();
    writeSuperficialVelocity();
    const scalar t = U_.mesh().time().value();
    const scalar dt = U_.mesh().time().deltaTValue();
    const bool withParticles =
        t >= nextParticleSnapshot_*particleInterval_ - 0.5*dt;

    const cfddem::GasRows gas(gasRows());
    if (withParticles)
    {
        file_->writeSnapshot(t, particleRows(), gas);
        nextParticleSnapshot_ = nextMultiple(t, particleInterval_);
    }
    else
    {
        file_->writeSnapshot(t, gas);
    }
    // the next is due at the next multiple of the interval
    nextSnapshot_ = nextMultiple(t, interval_);
}


void Foam::demCoupling::runOutput::mapCellsToFile()
{
    const fvMesh& mesh = U_.mesh();
    const std::vector<double> centres(file_->cellCentres());
    labelList rows(mesh.nCells(), -1);
    for (size_t i = 0; i < centres.size()/3; i++)
    {
        const point c(centres[3*i], centres[3*i + 1], centres[3*i + 2]);
        const label celli = mesh.findCell(c);
        if (celli >= 0)
        {
            rows[celli] = label(i);
        }
    }
    const label unmatched = rows.find(-1);
    if (unmatched >= 0)
    {
        FatalErrorInFunction
            << "cell " << unmatched << " at " << mesh.C()[unmatched] << " holds"
            << " none of the cell centres of the run's HDF5 file: not the mesh"
            << " it was written on" << exit(FatalError);
    }
    // the split that wrote the file, or another (a run resumed on other ranks)
    const label offset = globalIndex(mesh.nCells()).localStart();
    bool inRankOrder = true;
    forAll(rows, celli)
    {
        inRankOrder = inRankOrder && rows[celli] == offset + celli;
    }
    if (returnReduce(inRankOrder, andOp<bool>()))
    {
        fileRows_.clear();
        return;
    }
    fileRows_ = rows;
    Info<< "HDF5 output: the run is split otherwise than when its file was"
        << " written; its gas snapshots go in the file's cell order" << endl;
}


cfddem::GasRows Foam::demCoupling::runOutput::gasRows() const
{
    cfddem::GasRows gas;
    const scalarField& eps = cloud_.voidfraction().primitiveField();
    gas.voidage.assign(eps.begin(), eps.end());
    for (const vector& u : U_.primitiveField())
    {
        gas.U.insert(gas.U.end(), {u.x(), u.y(), u.z()});
    }
    for (const scalar pk : p_.primitiveField())
    {
        gas.p.push_back(pk*rho_.value());
    }
    if (fileRows_.empty())
    {
        return gas;
    }
    // another split than the file's: every rank's rows to the master, which
    // passes them all in the file's order (the gas is small beside the beads)
    const label me = Pstream::myProcNo();
    auto gathered = [me](const std::vector<double>& mine)
    {
        List<scalarList> all(Pstream::nProcs());
        all[me].resize(label(mine.size()));
        std::copy(mine.begin(), mine.end(), all[me].begin());
        Pstream::gatherList(all);
        return all;
    };
    List<labelList> rows(Pstream::nProcs());
    rows[me] = fileRows_;
    Pstream::gatherList(rows);
    const List<scalarList> voidage(gathered(gas.voidage));
    const List<scalarList> U(gathered(gas.U));
    const List<scalarList> p(gathered(gas.p));
    cfddem::GasRows inFileOrder;
    if (Pstream::master())
    {
        const label n = label(file_->cells());
        inFileOrder.voidage.resize(n);
        inFileOrder.U.resize(3*n);
        inFileOrder.p.resize(n);
        forAll(rows, proci)
        {
            forAll(rows[proci], j)
            {
                const label i = rows[proci][j];
                inFileOrder.voidage[i] = voidage[proci][j];
                for (label d = 0; d < 3; d++)
                {
                    inFileOrder.U[3*i + d] = U[proci][3*j + d];
                }
                inFileOrder.p[i] = p[proci][j];
            }
        }
    }
    return inFileOrder;
}


cfddem::ParticleRows Foam::demCoupling::runOutput::particleRows() const
{
    const cfddem::DemEngine& dem = cloud_.dem();
    cfddem::ParticleRows particles;
    const int n = dem.nLocal();
    particles.id.reserve(n);
    for (int i = 0; i < n; i++)
    {
        double force[3];
        dem.fluidForce(i, force);
        const double* x = dem.position(i);
        const double* v = dem.velocity(i);
        particles.id.push_back(dem.id(i));
        particles.position.insert(particles.position.end(), x, x + 3);
        particles.velocity.insert(particles.velocity.end(), v, v + 3);
        particles.radius.push_back(dem.radius(i));
        particles.force.insert(particles.force.end(), force, force + 3);
    }
    return particles;
}


Foam::scalar Foam::demCoupling::runOutput::pressureDrop() const
{
    return rho_.value()*(areaAverage(p_, inletPatch_) - areaAverage(p_, outletPatch_));
}


Foam::scalar Foam::demCoupling::runOutput::probeVoidage() const
{
    const scalar local =
        probeCell_ >= 0 ? cloud_.voidfraction()[probeCell_] : -GREAT;
    return returnReduce(local, maxOp<scalar>());
}


void Foam::demCoupling::runOutput::write()
{
    if (!enabled_)
    {
        return;
    }
    const Time& runTime = U_.mesh().time();
    try
    {
        file_->appendSeries({runTime.value(), pressureDrop(), probeVoidage()});
        if (runTime.value() >= nextSnapshot_*interval_ - 0.5*runTime.deltaTValue())
        {
            writeSnapshot();
        }
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}


void Foam::demCoupling::runOutput::flush()
{
    if (!enabled_)
    {
        return;
    }
    try
    {
        file_->flush();
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}


// ************************************************************************* //
