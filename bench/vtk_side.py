"""The VTK side of bench/vtk_compare.py: VTK's offscreen window, its timed frames, and the
scenes drawn with vtkPointGaussianMapper (the bench scene, and one splat that checks VTK's
footprint against psplat's Gaussian) and with VTK's volume mappers (the head CT)."""

import array
import math
import statistics
import time
from pathlib import Path


def vtk_modules():
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementations)
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    return True


def render_window(size):
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow
    renderer = vtkRenderer()
    renderer.SetBackground(0.0, 0.0, 0.0)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size, size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    return renderer, window


def gl_renderer(window):
    for line in window.ReportCapabilities().splitlines():
        if line.startswith("OpenGL renderer string:"):
            return line.split(":", 1)[1].strip()
    return "unknown"


def time_frames(window, warmup, frames):
    """Milliseconds of each timed Render(), to completion (glFinish), after `warmup` frames."""
    times = []
    for i in range(warmup + frames):
        start = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        if i >= warmup:
            times.append(1e3 * (time.perf_counter() - start))
    return times


def read_pixels(window):
    """The window's RGB as a flat list."""
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    scalars = grab.GetOutput().GetPointData().GetScalars()
    return [scalars.GetValue(i) for i in range(scalars.GetNumberOfValues())]


def splat_actor(xyz, rgb, sigma_world):
    """vtkPointGaussianMapper's default splat: exp(-d^2 / (2 sigma^2)), sigma its scale factor,
    drawn on a triangle around 3 sigma; psplat's Gaussian has sigma = radius / 3 truncated at
    the radius, so the scale factor is a third of psplat's world radius."""
    from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints, vtkUnsignedCharArray
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkRenderingCore import vtkActor
    from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLPointGaussianMapper
    coordinates = vtkFloatArray()
    coordinates.SetNumberOfComponents(3)
    coordinates.SetVoidArray(xyz, len(xyz), 1)
    points = vtkPoints()
    points.SetData(coordinates)
    colours = vtkUnsignedCharArray()
    colours.SetNumberOfComponents(3)
    colours.SetVoidArray(rgb, len(rgb), 1)
    polydata = vtkPolyData()
    polydata.SetPoints(points)
    polydata.GetPointData().SetScalars(colours)
    mapper = vtkOpenGLPointGaussianMapper()
    mapper.SetInputData(polydata)
    mapper.SetScaleFactor(sigma_world)
    mapper.SetEmissive(0)  # alpha blending ("over"), not additive
    mapper.SetColorModeToDirectScalars()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetOpacity(0.5)  # psplat bench's alpha
    actor._keep = (xyz, rgb, coordinates, colours)  # the arrays VTK reads without copying
    return actor


def bench_camera(renderer):
    """psplat bench's camera: at the origin looking along +z, image up -y, 90 degrees."""
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.0, 0.0, 0.0)
    camera.SetFocalPoint(0.0, 0.0, 1.0)
    camera.SetViewUp(0.0, -1.0, 0.0)
    camera.SetViewAngle(90.0)
    camera.SetClippingRange(1.0, 1000.0)


def vtk_footprint_check(size):
    """One white splat of radius 32 px at the centre: its full width at half maximum along the
    centre row must be a Gaussian's with sigma = 32 / 3 px, 2 sqrt(2 ln 2) 32 / 3 = 25.1 px."""
    focal, depth, radius_px = 0.5 * size, 0.25 * size, 32.0
    actor = splat_actor(array.array("f", (0.0, 0.0, depth)), array.array("B", (255, 255, 255)),
                        radius_px / 3.0 * depth / focal)
    renderer, window = render_window(size)
    renderer.AddActor(actor)
    bench_camera(renderer)
    window.Render()
    pixels = read_pixels(window)
    window.Finalize()
    row = [pixels[3 * (size // 2 * size + i)] for i in range(size)]
    peak = max(row)
    measured = sum(1 for v in row if v >= 0.5 * peak)
    expected = 2.0 * math.sqrt(2.0 * math.log(2.0)) * radius_px / 3.0
    return measured, expected, peak


def vtk_splats(xyz, rgb, radius_px, depth, focal, size, peeling, warmup, frames, peels):
    renderer, window = render_window(size)
    if peeling:
        window.SetAlphaBitPlanes(1)
        renderer.SetUseDepthPeeling(1)
        renderer.SetMaximumNumberOfPeels(peels)
        renderer.SetOcclusionRatio(0.0)
    renderer.AddActor(splat_actor(xyz, rgb, radius_px / 3.0 * depth / focal))
    bench_camera(renderer)
    times = time_frames(window, warmup, frames)
    device = gl_renderer(window)
    used_peeling = bool(renderer.GetLastRenderingUsedDepthPeeling())
    window.Finalize()
    return times, device, used_peeling


def save_png(window, path):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(str(path))
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def vtk_head_ct(nrrd, scene, size, mapper_kind, warmup, frames, images=None):
    """The head CT with scenes/head_ct.json's camera and transfer functions. VTK's camera is
    given the same eye, target, up and vertical field of view, which fixes the same pinhole
    view (both orthogonalise `up` against the view direction); the volume's world is the
    sample grid scaled by the file's spacings in both."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkIOImage import vtkNrrdReader
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkLight, vtkVolume, vtkVolumeProperty
    from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper
    tf = scene["source"]["transfer_function"]
    shading = scene["source"]["shading"]
    reader = vtkNrrdReader()
    reader.SetFileName(str(nrrd))
    reader.Update()
    opacity = vtkPiecewiseFunction()
    for x, y in tf["opacity"]:
        opacity.AddPoint(x, y)
    gradient = vtkPiecewiseFunction()
    for x, y in tf["gradient_opacity"]:
        gradient.AddPoint(x, y)
    colour = vtkColorTransferFunction()
    for x, (r, g, b) in tf["color"]:
        colour.AddRGBPoint(x, r, g, b)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetGradientOpacity(gradient)
    prop.SetColor(colour)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetAmbient(shading["ambient"])
    prop.SetDiffuse(shading["diffuse"])
    prop.SetSpecular(0.0)
    if mapper_kind == "fixed-point":
        mapper = vtkFixedPointVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)  # full quality every frame
    else:
        mapper = vtkSmartVolumeMapper()
        if mapper_kind == "smart-raycast":
            mapper.SetRequestedRenderModeToRayCast()
        else:
            mapper.SetRequestedRenderModeToGPU()
    mapper.SetInputConnection(reader.GetOutputPort())
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer, window = render_window(size)
    renderer.AddVolume(volume)
    cam = scene["camera"]
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*cam["eye"])
    camera.SetFocalPoint(*cam["target"])
    camera.SetViewUp(*cam["up"])
    camera.SetViewAngle(cam["fov_y_deg"])
    renderer.ResetCameraClippingRange()
    light = vtkLight()  # the scene's directional light, in world coordinates
    light.SetLightTypeToSceneLight()
    light.SetPositional(0)
    light.SetFocalPoint(*cam["target"])
    light.SetPosition(*[t + 1000.0 * l for t, l in zip(cam["target"], shading["light"])])
    renderer.AddLight(light)
    times = time_frames(window, warmup, frames)
    if images:
        save_png(window, Path(images) / ("vtk_head_%s.png" % mapper_kind))
    pixels = read_pixels(window)
    covered = sum(1 for i in range(0, len(pixels), 3) if pixels[i] or pixels[i + 1] or pixels[i + 2]) / (size * size)
    sample = mapper.GetSampleDistance() if mapper_kind == "fixed-point" else None
    device = gl_renderer(window)
    window.Finalize()
    return statistics.median(times), covered, sample, device
