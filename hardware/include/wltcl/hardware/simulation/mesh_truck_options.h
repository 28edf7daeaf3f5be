#pragma once

#include <QCommandLineParser>

#include <optional>

#include "wltcl/core/simulation/loading_bay.h"

namespace wltcl::hardware {

// The command-line options that park a mesh truck in the simulated bay (wltcl-sim and
// wltcl-cli scan --simulated): --truck-mesh FILE.gltf, --truck-pose X,Y,YAW, --truck-mesh-skip
// NODE (repeatable) and --truck-truth FILE.
void addMeshTruckOptions(QCommandLineParser& parser);

// The mesh truck the options name, none without --truck-mesh. Throws core::InputError naming the
// file, the option or the field.
std::optional<core::MeshTruck> meshTruckFrom(const QCommandLineParser& parser);

}  // namespace wltcl::hardware
