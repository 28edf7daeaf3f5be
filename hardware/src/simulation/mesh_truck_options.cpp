#include "wltcl/hardware/simulation/mesh_truck_options.h"

#include <string>
#include <vector>

#include "wltcl/core/common/input_error.h"

namespace wltcl::hardware {

void addMeshTruckOptions(QCommandLineParser& parser) {
    parser.addOption({QStringLiteral("truck-mesh"),
                      QStringLiteral("Simulated bay: park this glTF truck (third-party geometry) instead of a generated one."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("truck-pose"),
                      QStringLiteral("Where the mesh's origin stands in the world frame and its heading, X,Y,YAW in m, m, "
                                     "deg (default: the parking area's centre, 0)."),
                      QStringLiteral("x,y,yaw")});
    parser.addOption({QStringLiteral("truck-mesh-skip"),
                      QStringLiteral("Leave out the mesh's nodes whose name starts with this (repeatable), e.g. a "
                                     "tarpaulin over the bed."),
                      QStringLiteral("node")});
    parser.addOption({QStringLiteral("truck-truth"),
                      QStringLiteral("The mesh truck's key points, JSON {\"keypoints\": [[x, y, z] x 8]} in the mesh "
                                     "frame, K1..K8: scores the result."),
                      QStringLiteral("file")});
}

std::optional<core::MeshTruck> meshTruckFrom(const QCommandLineParser& parser) {
    const bool mesh = parser.isSet(QStringLiteral("truck-mesh"));
    for (const char* option : {"truck-pose", "truck-mesh-skip", "truck-truth"})
        if (!mesh && parser.isSet(QString::fromLatin1(option)))
            throw core::InputError(std::string("--") + option + " needs --truck-mesh");
    if (!mesh) return std::nullopt;
    std::vector<std::string> skip;
    for (const QString& node : parser.values(QStringLiteral("truck-mesh-skip"))) skip.push_back(node.toStdString());
    return core::loadMeshTruck(parser.value(QStringLiteral("truck-mesh")).toStdString(), skip,
                               parser.value(QStringLiteral("truck-pose")).toStdString(),
                               parser.value(QStringLiteral("truck-truth")).toStdString(), core::YardSettings{});
}

}  // namespace wltcl::hardware
