#!/usr/bin/env python3
"""VTK peer for `tcvol bench --peers`: the bench orbit rendered by VTK's
vtkFixedPointVolumeRayCastMapper, matched to tcvol's scene as closely as VTK allows.

Input: a scene.json written by the bench (bench/peers.cpp): the normalised volume as raw
float32 (x fastest) with its dims, spacing and origin (the grid centred on the origin, as in
docs/rendering-model.md section 1), the TF control points (v, r, g, b, a), the image size, the
sample distance and opacity unit distance (L0), shading on/off, the thread count and, per
view, our camera frame (u, v, d) and scale (world units per pixel).

Output, in --out: view_NNN.pfm for the requested views (linear RGB read back from the 8-bit
framebuffer, top row converted to the PFM's bottom-first order, as tcvol writes PFM) and
stats.json with the frame times (wall time of vtkRenderWindow.Render after one warm-up
frame, median and p90 over the orbit). Run it under `xvfb-run -a` (offscreen window).

Every known mismatch with tcvol's rendering model is listed in bench/README.md.
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support


def quantile(values, q):
    """Linear interpolation between order statistics, as tcvol's bench::quantile."""
    v = sorted(values)
    pos = q * (len(v) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def write_pfm(path, rgb_bottom_first):
    """rgb_bottom_first: H x W x 3 float array whose row 0 is the image's bottom row."""
    h, w, _ = rgb_bottom_first.shape
    with open(path, "wb") as f:
        f.write(b"PF\n%d %d\n-1.0\n" % (w, h))
        f.write(np.ascontiguousarray(rgb_bottom_first, dtype="<f4").tobytes())


def transfer_functions(points):
    """VTK keeps one node per x: a TF step (two points at one v) becomes a 1e-6-wide ramp."""
    ctf = vtk.vtkColorTransferFunction()
    otf = vtk.vtkPiecewiseFunction()
    last = None
    for v, r, g, b, a in points:
        if last is not None and v <= last:
            v = last + 1e-6
        ctf.AddRGBPoint(v, r, g, b)
        otf.AddPoint(v, a)
        last = v
    ctf.ClampingOn()
    otf.ClampingOn()
    return ctf, otf


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scene", required=True, help="scene.json written by tcvol bench")
    ap.add_argument("--out", required=True, help="folder for view_NNN.pfm and stats.json")
    args = ap.parse_args()
    with open(args.scene) as f:
        sc = json.load(f)
    os.makedirs(args.out, exist_ok=True)

    vol = sc["volume"]
    nx, ny, nz = vol["dims"]
    data = np.fromfile(vol["path"], dtype="<f4")
    if data.size != nx * ny * nz:
        sys.exit("vtk_peer: %s holds %d floats, expected %d" % (vol["path"], data.size, nx * ny * nz))
    image = vtk.vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*vol["spacing"])
    image.SetOrigin(*vol["origin"])
    scalars = numpy_support.numpy_to_vtk(data, deep=True, array_type=vtk.VTK_FLOAT)
    scalars.SetName("v")
    image.GetPointData().SetScalars(scalars)

    threads = int(sc["threads"])
    vtk.vtkMultiThreader.SetGlobalMaximumNumberOfThreads(threads)
    vtk.vtkMultiThreader.SetGlobalDefaultNumberOfThreads(threads)

    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetNumberOfThreads(threads)
    mapper.AutoAdjustSampleDistancesOff()  # else it coarsens sampling to hit an interactive rate
    mapper.LockSampleDistanceToInputSpacingOff()
    mapper.SetSampleDistance(sc["sample_distance"])
    mapper.SetInteractiveSampleDistance(sc["sample_distance"])
    mapper.SetImageSampleDistance(1.0)  # one ray per pixel
    mapper.SetMinimumImageSampleDistance(1.0)
    mapper.SetMaximumImageSampleDistance(1.0)

    ctf, otf = transfer_functions(sc["tf"])
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(sc["opacity_unit_distance"])  # a is the opacity of an L0 slab
    prop.SetInterpolationTypeToLinear()
    if sc["shading"]:
        prop.ShadeOn()
        prop.SetAmbient(0.3)
        prop.SetDiffuse(0.7)
        prop.SetSpecular(0.2)
        prop.SetSpecularPower(20)
        # Mismatch: where the gradient vanishes VTK keeps only the ambient term (its gradient
        # shader is not reachable from Python to change that); the contract keeps the colour.
    else:
        prop.ShadeOff()

    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    W, H = int(sc["width"]), int(sc["height"])
    ren = vtk.vtkRenderer()
    ren.SetBackground(0, 0, 0)
    ren.AddVolume(volume)
    ren.TwoSidedLightingOn()
    light = vtk.vtkLight()  # head-light: at the camera, toward the focal point (l = h = -w)
    light.SetLightTypeToHeadlight()
    light.SetIntensity(1.0)
    light.SetColor(1, 1, 1)  # diffuse and specular colour
    light.SetAmbientColor(1, 1, 1)  # VTK's default is black: no ambient term at all
    ren.AutomaticLightCreationOff()
    ren.AddLight(light)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(W, H)
    win.AddRenderer(ren)

    cam = ren.GetActiveCamera()
    cam.ParallelProjectionOn()
    diag = float(sc["diagonal"])
    dist = 2.0 * diag + 1.0

    def set_view(view):
        d = np.array(view["d"], dtype=float)
        cam.SetFocalPoint(0.0, 0.0, 0.0)
        cam.SetPosition(*(d * dist))
        cam.SetViewUp(*view["v"])
        cam.SetParallelScale(0.5 * H * float(view["scale"]))  # half the image height, world units
        cam.SetClippingRange(dist - diag, dist + diag)

    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()

    views = sc["views"]
    save = set(int(i) for i in sc.get("save", range(len(views))))

    set_view(views[0])  # warm-up: gradients, tables, first-touch allocations
    t0 = time.perf_counter()
    win.Render()
    warmup_ms = (time.perf_counter() - t0) * 1000

    frames, ms = [], []
    for i, view in enumerate(views):
        set_view(view)
        t0 = time.perf_counter()
        win.Render()
        t = (time.perf_counter() - t0) * 1000
        ms.append(t)
        frames.append({"view": i, "azimuth": view["azimuth"], "elevation": view["elevation"], "ms": t,
                       "mapper_ms": mapper.GetTimeToDraw() * 1000})
        if i in save:
            grab.Modified()
            grab.Update()
            out = grab.GetOutput()
            w, h, _ = out.GetDimensions()
            rgb = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
            # VTK images are bottom row first, as PFM is: write the rows as they come.
            write_pfm(os.path.join(args.out, "view_%03d.pfm" % i), rgb.astype(np.float32) / 255.0)

    stats = {
        "peer": "vtk",
        "vtk_version": vtk.vtkVersion.GetVTKVersion(),
        "mapper": "vtkFixedPointVolumeRayCastMapper",
        "width": W,
        "height": H,
        "shading": bool(sc["shading"]),
        "threads": threads,
        "image_bits": 8,
        "preprocess_ms": warmup_ms,
        "median_ms": quantile(ms, 0.5),
        "p90_ms": quantile(ms, 0.9),
        "frames": frames,
    }
    with open(os.path.join(args.out, "stats.json"), "w") as f:
        json.dump(stats, f, indent=1)
    print("vtk: %dx%d %s: median %.2f ms, p90 %.2f ms over %d views (warm-up %.0f ms)" %
          (W, H, "shaded" if sc["shading"] else "unshaded", stats["median_ms"], stats["p90_ms"], len(views), warmup_ms))


if __name__ == "__main__":
    main()
