"""A function object's table over a resumed run. OpenFOAM writes the table of a function object
to <case>/postProcessing/<name>/<start time>/<file>; a run resumed from a checkpoint at t0
starts a new one in <t0>/. The interrupted run's rows past t0 (written after its last
checkpoint) are replaced by the resumed run's, which start just after t0.

A run resumed from t0 a second time (its first resume cut off too) finds <t0>/<file> there:
OpenFOAM then writes <t0>/<stem>_<t0><ext> beside it (writeFile::createFile), and a third
go overwrites that one, so the table of the latest go from t0 is that file where it exists."""
import os


def restart_tables(folder, file):
    """[(path, until)] of <folder>/<start time>/<file> (or its <stem>_<start time><ext>), by
    start time: keep each table's rows with time <= until (the next table's start; infinity
    for the last). [] where none."""
    stem, ext = os.path.splitext(file)
    starts = []
    for name in os.listdir(folder) if os.path.isdir(folder) else []:
        try:
            start = float(name)
        except ValueError:
            continue
        for candidate in (f"{stem}_{name}{ext}", file):
            path = os.path.join(folder, name, candidate)
            if os.path.isfile(path):
                starts.append((start, path))
                break
    starts.sort()
    ends = [start * (1 + 1e-12) + 1e-12 for start, _ in starts[1:]] + [float("inf")]
    return [(path, until) for (_, path), until in zip(starts, ends)]
