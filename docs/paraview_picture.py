"""Remakes docs/paraview.png: ParaView's own picture of a run's VTK files, the default scene's
droplet (oscillating water, CSF, N = 1261) at three snapshot times (released stretched, round,
compressed: half a period), coloured by density.

    cargo run --release -- run scenarios/paper/oscillating_csf_1261.yaml --vtk --out out/paraview \
        --set 'output.snapshot_times=[0.0, 0.007, 0.014]' --set run.end_time=0.015
    xvfb-run -a pvbatch docs/paraview_picture.py out/paraview/snapshots.pvd docs/paraview.png

(pvbatch and xvfb-run: Debian's `paraview`, `python3-paraview` and `xvfb` packages; ParaView
5.11. The run stops at 15 ms: its snapshots are those of the whole 95 ms scene.)
"""

import sys

from paraview.simple import (
    AssignViewToLayout,
    ColorBy,
    CreateLayout,
    CreateView,
    GetColorTransferFunction,
    GetScalarBar,
    PVDReader,
    SaveScreenshot,
    Show,
    Text,
)

pvd_path, png_path = sys.argv[1], sys.argv[2]
reader = PVDReader(FileName=pvd_path)
times = list(reader.TimestepValues)

density = GetColorTransferFunction("density")
density.ApplyPreset("Cool to Warm", True)

# Three cells side by side, the last wider to hold the colour bar beside its droplet.
layout = CreateLayout("droplet")
left = layout.SplitHorizontal(0, 0.29)
middle = layout.SplitHorizontal(left + 1, 0.29 / 0.71)
cells = [left, middle, middle + 1]
for k, time in enumerate(times):
    view = CreateView("RenderView")
    AssignViewToLayout(view=view, layout=layout, hint=cells[k])
    view.ViewTime = time
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    view.UseColorPaletteForBackground = 0
    display = Show(reader, view)
    display.SetRepresentationType("Point Gaussian")
    display.ShaderPreset = "Plain circle"
    # Half the spacing (0.1 mm): the particles touch as they are packed.
    display.GaussianRadius = 5.0e-5
    ColorBy(display, ("POINTS", "density"))
    display.LookupTable = density
    bar = GetScalarBar(density, view)
    bar.Title = "density (kg/m^3)"
    bar.ComponentTitle = ""
    bar.HorizontalTitle = 1
    bar.UseCustomLabels = 1
    bar.CustomLabels = [1000.0, 1001.0, 1002.0, 1003.0]
    bar.AddRangeLabels = 0
    bar.LabelFormat = "%.0f"
    bar.WindowLocation = "Any Location"
    bar.Position = [0.8, 0.12]
    bar.ScalarBarLength = 0.6
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    bar.Visibility = k == len(times) - 1
    label = Text(Text=f"t = {1e3 * time:.1f} ms")
    shown = Show(label, view)
    shown.Color = [0.1, 0.1, 0.1]
    shown.WindowLocation = "Upper Left Corner"
    view.InteractionMode = "2D"
    view.ResetCamera()
    view.CameraParallelScale = 2.8e-3

# Fixed over the panels, about the Laplace start's 1001.4 kg/m^3 (p = sigma/R_eq), so they compare.
density.AutomaticRescaleRangeMode = "Never"
density.RescaleTransferFunction(999.5, 1003.5)
layout.SetSize(1200, 400)
SaveScreenshot(png_path, layout, ImageResolution=[1200, 400], TransparentBackground=0)
