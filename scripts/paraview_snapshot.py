# One snapshot of a gsx run rendered by ParaView (docs/formats.md): grains as spheres of their
# radius coloured by b, plate grains grey, seen along z. How docs/figures/paraview_quickstart_b.png
# was drawn; needs Debian's paraview and python3-paraview (and xvfb-run without a display):
#   xvfb-run -a pvbatch scripts/paraview_snapshot.py W/stages/<key>/vtk/particles_<k>.vtp OUT.png
import sys
from paraview.simple import *
grains = XMLPolyDataReader(FileName=[sys.argv[1]])
view = CreateView('RenderView'); view.ViewSize = [1000, 760]
view.Background = [1, 1, 1]
try: view.UseColorPaletteForBackground = 0
except Exception: pass
view.OrientationAxesVisibility = 0
glyph = Glyph(Input=grains, GlyphType='Sphere')
glyph.ScaleArray = ['POINTS', 'radius']; glyph.ScaleFactor = 2.0; glyph.GlyphMode = 'All Points'
glyph.GlyphType.ThetaResolution = 16; glyph.GlyphType.PhiResolution = 16
d = Show(glyph, view); ColorBy(d, ('POINTS', 'b'))
lut = GetColorTransferFunction('b'); lut.ApplyPreset('Viridis (matplotlib)', True)
lut.NanColor = [0.7, 0.7, 0.7]
lut.RescaleTransferFunction(0.0, 0.02)
bar = GetScalarBar(lut, view); bar.Title = 'b'; bar.ComponentTitle = ''
bar.TitleColor = [0, 0, 0]; bar.LabelColor = [0, 0, 0]
d.SetScalarBarVisibility(view, True)
view.CameraPosition = [0.0055, 0.0008, 0.05]; view.CameraFocalPoint = [0.0055, 0.0008, 0]
view.CameraViewUp = [0, 1, 0]
view.ResetCamera(); view.CameraParallelProjection = 1
Render(view)
SaveScreenshot(sys.argv[2], view, ImageResolution=[1000, 760])
