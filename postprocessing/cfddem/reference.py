"""The reference-solver format (docs/reference-format.md): tables of a run's raw analysis
data, as CSV files in a folder or as groups of one HDF5 file, every column with its unit.

A table is a dict {column name: 1-D array}; :class:`ReferenceData` holds the tables present.
Reading checks every column name and unit and raises :class:`ReferenceFormatError` naming the
file, the column and what was expected."""
import csv
import os
import re
from dataclasses import dataclass, field

import numpy as np

from .run import AnalysisInputError

FORMAT = "cfdDem-reference-1"

# table -> [(column, unit)], in the order written
TABLES = {
    "probe_voidage": [("time", "s"), ("voidage", "-")],
    "solid_velocity": [("x", "m"), ("z", "m"), ("ux", "m/s"), ("uz", "m/s")],
    "bubbles": [("time", "s"), ("x", "m"), ("z", "m"), ("diameter", "m")],
    "bubble_rise": [("time", "s"), ("z", "m"), ("rise_velocity", "m/s")],
    "bubble_events": [("start", "s"), ("end", "s"), ("coalescences", "-"), ("breakups", "-")],
    "pressure_drop": [("time", "s"), ("pressure_drop", "Pa")],
}
DIMENSIONLESS = {"-", "1", ""}
_HEADER = re.compile(r"^\s*(?P<name>[^\[\]]*?)\s*\[(?P<unit>[^\[\]]*)\]\s*$")


class ReferenceFormatError(AnalysisInputError):
    """A reference file that does not follow docs/reference-format.md."""


@dataclass
class ReferenceData:
    source: str
    tables: dict = field(default_factory=dict)

    def has(self, table):
        return table in self.tables

    def from_time(self, start):
        """The same data without the rows of its timed tables (the series, bubbles and rise
        velocities) before ``start`` s: what ``--start`` leaves of our run."""
        tables = {}
        for table, columns in self.tables.items():
            if "time" in columns:
                keep = np.asarray(columns["time"], float) >= start
                columns = {name: np.asarray(values)[keep] for name, values in columns.items()}
            tables[table] = columns
        return ReferenceData(self.source, tables)


def column_label(name, unit):
    return f"{name} [{unit}]"


def expected_columns(table):
    return ", ".join(column_label(n, u) for n, u in TABLES[table])


def _same_unit(given, expected):
    given = given.strip()
    if expected == "-":
        return given in DIMENSIONLESS
    return given.replace(" ", "") == expected.replace(" ", "")


def _check_columns(path, table, columns):
    """``columns``: {name: unit}. Missing columns and wrong units are errors; others ignored."""
    for name, unit in TABLES[table]:
        if name not in columns:
            raise ReferenceFormatError(path, f"missing column '{column_label(name, unit)}' "
                                             f"(expected columns: {expected_columns(table)})")
        if not _same_unit(columns[name], unit):
            raise ReferenceFormatError(path, f"column '{name}' is in [{columns[name]}], expected "
                                             f"[{unit}] (write it as '{column_label(name, unit)}')")


def read_csv_table(path, table):
    """One table from a CSV file: header row 'name [unit],...', '#' lines are comments."""
    with open(path, newline="") as f:
        rows = [row for row in csv.reader(f)
                if row and not row[0].lstrip().startswith("#") and any(c.strip() for c in row)]
    if not rows:
        raise ReferenceFormatError(path, f"empty file (expected a header row: {expected_columns(table)})")
    header = rows[0]
    columns, position = {}, {}
    for i, cell in enumerate(header):
        match = _HEADER.match(cell)
        if not match:
            raise ReferenceFormatError(path, f"column '{cell.strip()}' has no unit in brackets "
                                             f"(expected columns: {expected_columns(table)})")
        name = match.group("name")
        if name in columns:
            raise ReferenceFormatError(path, f"column '{name}' appears twice")
        columns[name], position[name] = match.group("unit"), i
    _check_columns(path, table, columns)
    data = {name: np.empty(len(rows) - 1) for name, _ in TABLES[table]}
    for line_index, row in enumerate(rows[1:]):
        if len(row) != len(header):
            raise ReferenceFormatError(path, f"data row {line_index + 1} has {len(row)} values, "
                                             f"the header {len(header)} columns")
        for name, unit in TABLES[table]:
            text = row[position[name]].strip()
            try:
                data[name][line_index] = float(text)
            except ValueError:
                raise ReferenceFormatError(path, f"data row {line_index + 1}: '{text}' in column "
                                                 f"'{column_label(name, unit)}' is not a number")
    return data


def read_hdf5_tables(path):
    import h5py
    if not h5py.is_hdf5(path):
        raise ReferenceFormatError(path, "not an HDF5 file")
    tables = {}
    try:
        with h5py.File(path, "r") as f:
            for table in TABLES:
                if table not in f:
                    continue
                group = f[table]
                columns, data = {}, {}
                for name in group:
                    if "units" not in group[name].attrs:
                        raise ReferenceFormatError(path, f"dataset /{table}/{name} has no 'units' attribute")
                    unit = group[name].attrs["units"]
                    columns[name] = unit.decode() if isinstance(unit, bytes) else str(unit)
                _check_columns(f"{path}:/{table}", table, columns)
                for name, _ in TABLES[table]:
                    data[name] = np.asarray(group[name][()], float).reshape(-1)
                lengths = {len(v) for v in data.values()}
                if len(lengths) > 1:
                    raise ReferenceFormatError(path, f"the columns of /{table} differ in length")
                tables[table] = data
    except OSError as error:
        raise ReferenceFormatError(path, f"unreadable HDF5 file (truncated or corrupt?): {error}")
    return tables


def read_reference(path):
    """A :class:`ReferenceData` from a folder of ``<table>.csv`` files or one ``.h5`` file."""
    path = str(path)
    if not os.path.exists(path):
        raise ReferenceFormatError(path, "no such file or folder")
    if os.path.isdir(path):
        tables = {table: read_csv_table(os.path.join(path, table + ".csv"), table)
                  for table in TABLES if os.path.isfile(os.path.join(path, table + ".csv"))}
    else:
        tables = read_hdf5_tables(path)
    if not tables:
        raise ReferenceFormatError(path, "holds none of the reference tables ("
                                         + ", ".join(t + ".csv" for t in TABLES)
                                         + "; see docs/reference-format.md)")
    return ReferenceData(path, tables)


def write_reference(data, path):
    """Write ``data`` as a folder of CSV files, or as one HDF5 file if ``path`` ends in .h5."""
    path = str(path)
    if path.endswith((".h5", ".hdf5")):
        import h5py
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with h5py.File(path, "w") as f:
            f.attrs["format"] = FORMAT
            for table, columns in data.tables.items():
                group = f.create_group(table)
                for name, unit in TABLES[table]:
                    group.create_dataset(name, data=np.asarray(columns[name], float))
                    group[name].attrs["units"] = unit
        return path
    os.makedirs(path, exist_ok=True)
    for table, columns in data.tables.items():
        with open(os.path.join(path, table + ".csv"), "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow([column_label(n, u) for n, u in TABLES[table]])
            values = [np.asarray(columns[n], float) for n, _ in TABLES[table]]
            for row in zip(*values):
                writer.writerow([f"{v:.10g}" for v in row])
    return path


def reference_from_analysis(analysis):
    """Our run's analysis data in the reference format (what ``cfdDemExportReference`` writes)."""
    run, t, vel = analysis.run, analysis.tables, analysis.velocity
    in_series = run.series_time >= analysis.start_time
    xx, zz = np.meshgrid(vel.grid.x, vel.grid.z)
    ok = vel.has_particles
    tables = {
        "probe_voidage": {"time": run.series_time[in_series], "voidage": run.probe_voidage[in_series]},
        "solid_velocity": {"x": xx[ok], "z": zz[ok], "ux": vel.ux[ok], "uz": vel.uz[ok]},
        "bubbles": {"time": t.time, "x": t.x, "z": t.z, "diameter": t.diameter},
        "bubble_rise": {"time": t.rise_time, "z": t.rise_z, "rise_velocity": t.rise_velocity},
        "bubble_events": {"start": t.interval_start, "end": t.interval_end,
                          "coalescences": t.coalescences, "breakups": t.breakups},
        "pressure_drop": {"time": run.series_time[in_series], "pressure_drop": run.pressure_drop[in_series]},
    }
    return ReferenceData(run.path, tables)


def export_main(argv=None):
    """cfdDemExportReference <case or .h5> <out folder or .h5> [--start S] [--window S] [--distributor Z]"""
    import argparse
    from .analyse import analyse_run
    from .run import add_run_options, load_run_of
    parser = argparse.ArgumentParser(prog="cfdDemExportReference",
                                     description="write a run's analysis data in the reference "
                                                 "format of docs/reference-format.md")
    parser.add_argument("source", help="case folder or .h5 file of a run")
    parser.add_argument("out", help="output folder (CSV files) or .h5 file")
    add_run_options(parser)
    args = parser.parse_args(argv)
    analysis = analyse_run(load_run_of(args, args.source), args.window, args.start)
    out = write_reference(reference_from_analysis(analysis), args.out)
    print(f"wrote {out}")
    return 0
