"""Renders one snapshot of a run with ParaView: the gas voidage on the cells beside the
particles coloured by their speed, both seen through the slot (along y), to one PNG.
Run by postprocessing/bin/cfdDemSnapshot (which finds pvpython and a display)."""
import argparse
import os
import sys

from paraview.simple import (ColorBy, CreateView, ExtractCellsByType, GetColorTransferFunction, GetScalarBar, Render,
                             SaveScreenshot, Show, Transform, Xdmf3ReaderS)


def arguments(argv):
    parser = argparse.ArgumentParser(prog="cfdDemSnapshot", description=__doc__)
    parser.add_argument("run", help="case folder (its postProcessing/cfdDem.xmf) or .xmf file")
    parser.add_argument("--time", type=float, default=None, help="snapshot time (s); default the last")
    parser.add_argument("--out", default=None, help="PNG (default <case>/postProcessing/snapshot.png)")
    parser.add_argument("--height", type=int, default=800, help="picture height in pixels (default 800)")
    return parser.parse_args(argv)


def main(argv):
    args = arguments(argv)
    xmf = args.run
    if os.path.isdir(xmf):
        xmf = os.path.join(xmf, "postProcessing", "cfdDem.xmf")
    if not os.path.isfile(xmf):
        print(f"cfdDemSnapshot: error: {xmf}: no such file (run the case first)", file=sys.stderr)
        return 1
    out = args.out or os.path.join(os.path.dirname(xmf), "snapshot.png")
    reader = Xdmf3ReaderS(FileName=[xmf])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    # the particles' grid may have fewer times (particleSnapshotInterval): the last time of
    # both is the last particle snapshot, which the reader gives at the latest time anyway
    time = times[-1] if args.time is None else min(times, key=lambda t: abs(t - args.time))

    reader.UpdatePipeline(time)
    bounds = reader.GetDataInformation().GetBounds()
    width, height = bounds[1] - bounds[0], bounds[5] - bounds[4]
    gap = 0.4 * width  # the particles' panel sits beside the gas's
    view = CreateView("RenderView")
    bar_room = 170  # pixels each side for the colour bars
    picture = [int(args.height * (2 * width + gap) / height / 1.04) + 2 * bar_room, args.height]
    view.ViewSize = picture
    view.ViewTime = time
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0

    gas = Show(ExtractCellsByType(Input=reader, CellTypes=["Hexahedron"]), view)
    ColorBy(gas, ("CELLS", "voidage"))
    voidage = GetColorTransferFunction("voidage")
    voidage.RescaleTransferFunction(0.35, 1.0)
    beside = Transform(Input=ExtractCellsByType(Input=reader, CellTypes=["Polyvertex"]))
    beside.Transform.Translate = [width + gap, 0, 0]
    particles = Show(beside, view)
    particles.SetRepresentationType("Points")
    particles.PointSize = 2
    ColorBy(particles, ("POINTS", "velocity", "Magnitude"))
    speed = GetColorTransferFunction("velocity")
    speed.RescaleTransferFunction(0.0, 0.5)
    right = 1 - (bar_room - 20) / picture[0]
    for shown, lut, title, x in ((gas, voidage, "voidage", 0.01), (particles, speed, "particle speed (m/s)", right)):
        shown.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(lut, view)
        bar.Title, bar.ComponentTitle = title, ""
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        bar.WindowLocation = "Any Location"
        bar.Position = [x, 0.3]
        bar.ScalarBarLength = 0.4
        bar.RangeLabelFormat = "%-#.2g"

    Render(view)  # the first render places the camera on everything; ours replaces it
    centre = [bounds[0] + (2 * width + gap) / 2, bounds[2], bounds[4] + height / 2]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0], centre[1] - 1.0, centre[2]]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.52 * height
    Render(view)
    SaveScreenshot(out, view, ImageResolution=picture)
    print(f"cfdDemSnapshot: wrote {out} (t = {time:g} s)")
    return 0


if __name__ == "__main__":
    status = main(sys.argv[1:])
    sys.stdout.flush()
    sys.stderr.flush()
    # leave without ParaView's teardown, whose X calls can fail under Xvfb once the picture
    # is written (GLXBadContext)
    os._exit(status)
