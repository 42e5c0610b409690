#pragma once
// Running the peers in the bench: tcvol-peer-volpack (VolPack's shear-warp, 1 thread) and
// bench/vtk_peer.py (VTK's vtkFixedPointVolumeRayCastMapper under xvfb-run). Each writes PFM
// images of the requested orbit views and its frame times as JSON into a work folder; here
// they are run and read back. A peer that is missing or fails is a note, never an abort.
#include <map>
#include <string>
#include <vector>

#include "renderer/camera.h"
#include "renderer/grid.h"
#include "renderer/image.h"
#include "renderer/transfer_function.h"

namespace tcvol::bench {

struct PeerOutput {
  bool ran = false;
  std::string note;  // why it did not run, or what it said
  double medianMs = 0, p90Ms = 0, preprocessMs = 0;
  int threads = 1, imageBits = 8;
  std::map<int, Image> images;  // orbit view index -> image (our camera convention)
};

// The tcvol-peer-volpack to run: `configured`, else the one built with the bench, else "".
std::string findVolpackPeer(const std::string& configured);
// A python3 that imports vtk: `configured`, $TCVOL_PYTHON, /usr/bin/python3, python3; else "".
std::string findVtkPython(const std::string& configured);
std::string vtkPeerScript();  // bench/vtk_peer.py in the source tree

PeerOutput runVolpackPeer(const std::string& exe, const std::string& volumeSpec, const std::string& tfSpec, int width,
                          int height, double elevation, int views, const std::vector<int>& save, bool shading, double ert,
                          const std::string& workDir);

// Exports `grid` (the normalised field, float32 raw) and a scene.json (TF points, cameras,
// sampling, shading) into workDir, then runs the script.
PeerOutput runVtkPeer(const std::string& python, const Grid& grid, const TransferFunction& tf, int width, int height,
                      const std::vector<CameraParams>& orbit, const std::vector<int>& save, bool shading, double stepL0,
                      int threads, const std::string& workDir);

// Single-quotes a word for /bin/sh.
std::string shellQuote(const std::string& s);

}  // namespace tcvol::bench
