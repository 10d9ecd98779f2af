"""A function object's table over a resumed run. OpenFOAM writes the table of a function object
to <case>/postProcessing/<name>/<start time>/<file>; a run resumed from a checkpoint at t0
starts a new one in <t0>/. The interrupted run's rows past t0 (written after its last
checkpoint) are replaced by the resumed run's, which start just after t0."""
import os


def restart_tables(folder, file):
    """[(path, until)] of <folder>/<start time>/<file>, by start time: keep each table's rows
    with time <= until (the next table's start; infinity for the last). [] where none."""
    starts = []
    for name in os.listdir(folder) if os.path.isdir(folder) else []:
        try:
            start = float(name)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(folder, name, file)):
            starts.append((start, os.path.join(folder, name, file)))
    starts.sort()
    ends = [start * (1 + 1e-12) + 1e-12 for start, _ in starts[1:]] + [float("inf")]
    return [(path, until) for (_, path), until in zip(starts, ends)]
