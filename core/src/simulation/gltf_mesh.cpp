#include "wltcl/core/simulation/gltf_mesh.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

constexpr int kTriangles = 4;  // glTF primitive mode TRIANGLES

Eigen::Matrix4d localTransform(const tinygltf::Node& node) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (node.matrix.size() == 16) {
        for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = node.matrix[static_cast<std::size_t>(i)];
        return m;
    }
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3) t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
        t.rotate(Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    if (node.scale.size() == 3) t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
    return t.matrix();
}

class Reader {
public:
    Reader(const tinygltf::Model& model, const std::string& file, const std::vector<std::string>& skip,
           Material material)
        : model_(model), file_(file), skip_(skip), material_(material) {}

    void visit(int nodeIndex, const Eigen::Matrix4d& parent, int depth) {
        if (nodeIndex < 0 || nodeIndex >= static_cast<int>(model_.nodes.size()) || depth > 64)
            throw InputError(file_ + ": node index " + std::to_string(nodeIndex) + " is invalid");
        const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(nodeIndex)];
        for (const auto& prefix : skip_)
            if (node.name.rfind(prefix, 0) == 0) return;
        const Eigen::Matrix4d world = parent * localTransform(node);
        if (node.mesh >= 0) addMesh(node.mesh, world);
        for (const int child : node.children) visit(child, world, depth + 1);
    }

    TriangleMesh mesh;

private:
    const unsigned char* elementData(const tinygltf::Accessor& accessor, std::size_t& stride, std::size_t elementSize) {
        if (accessor.bufferView < 0 || accessor.bufferView >= static_cast<int>(model_.bufferViews.size()))
            throw InputError(file_ + ": accessor without a valid buffer view");
        const auto& view = model_.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
        if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size()))
            throw InputError(file_ + ": buffer view without a valid buffer");
        const auto& buffer = model_.buffers[static_cast<std::size_t>(view.buffer)];
        stride = view.byteStride ? view.byteStride : elementSize;
        const std::size_t start = view.byteOffset + accessor.byteOffset;
        if (accessor.count > 0 && start + (accessor.count - 1) * stride + elementSize > buffer.data.size())
            throw InputError(file_ + ": an accessor reaches past the end of its buffer");
        return buffer.data.data() + start;
    }

    std::vector<Eigen::Vector3f> positions(const tinygltf::Accessor& accessor, const Eigen::Matrix4d& world) {
        if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || accessor.type != TINYGLTF_TYPE_VEC3)
            throw InputError(file_ + ": POSITION must be float VEC3");
        std::size_t stride = 0;
        const unsigned char* data = elementData(accessor, stride, 12);
        std::vector<Eigen::Vector3f> result(accessor.count);
        for (std::size_t i = 0; i < accessor.count; ++i) {
            float v[3];
            std::memcpy(v, data + i * stride, sizeof v);
            const Eigen::Vector4d p = world * Eigen::Vector4d(v[0], v[1], v[2], 1.0);
            result[i] = Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(-p.z()), static_cast<float>(p.y()));
        }
        return result;
    }

    std::vector<std::uint32_t> indices(const tinygltf::Accessor& accessor) {
        const int type = accessor.componentType;
        const std::size_t size = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                                 : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                 : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                  : 0;
        if (size == 0) throw InputError(file_ + ": triangle indices must be unsigned integers");
        std::size_t stride = 0;
        const unsigned char* data = elementData(accessor, stride, size);
        std::vector<std::uint32_t> result(accessor.count);
        for (std::size_t i = 0; i < accessor.count; ++i) {
            std::uint32_t value = 0;
            std::memcpy(&value, data + i * stride, size);
            result[i] = value;
        }
        return result;
    }

    void addMesh(int meshIndex, const Eigen::Matrix4d& world) {
        if (meshIndex >= static_cast<int>(model_.meshes.size())) throw InputError(file_ + ": mesh index is invalid");
        for (const auto& primitive : model_.meshes[static_cast<std::size_t>(meshIndex)].primitives) {
            if (primitive.mode != kTriangles && primitive.mode != -1) continue;
            const auto found = primitive.attributes.find("POSITION");
            if (found == primitive.attributes.end()) continue;
            const auto vertices = positions(model_.accessors.at(static_cast<std::size_t>(found->second)), world);
            std::vector<std::uint32_t> order;
            if (primitive.indices >= 0) {
                order = indices(model_.accessors.at(static_cast<std::size_t>(primitive.indices)));
            } else {
                order.resize(vertices.size());
                for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
            }
            for (std::size_t t = 0; t + 2 < order.size(); t += 3) {
                if (order[t] >= vertices.size() || order[t + 1] >= vertices.size() || order[t + 2] >= vertices.size())
                    throw InputError(file_ + ": a triangle index is out of range");
                mesh.addTriangle(vertices[order[t]], vertices[order[t + 1]], vertices[order[t + 2]], material_, 0);
            }
        }
    }

    const tinygltf::Model& model_;
    std::string file_;
    const std::vector<std::string>& skip_;
    Material material_;
};

}  // namespace

TriangleMesh loadGltfMesh(const std::filesystem::path& path, const std::vector<std::string>& skipPrefixes,
                          Material material) {
    const std::string file = path.string();
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) throw InputError(file + ": no such file");
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string problem, warning;
    const bool binary = path.extension() == ".glb";
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &problem, &warning, file)
                           : loader.LoadASCIIFromFile(&model, &problem, &warning, file);
    if (!ok) throw InputError(file + ": not a readable glTF file (" + problem + ")");
    Reader reader(model, file, skipPrefixes, material);
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (model.scenes.empty()) {
        for (std::size_t n = 0; n < model.nodes.size(); ++n) reader.visit(static_cast<int>(n), Eigen::Matrix4d::Identity(), 0);
    } else {
        for (const int node : model.scenes.at(static_cast<std::size_t>(scene)).nodes)
            reader.visit(node, Eigen::Matrix4d::Identity(), 0);
    }
    if (reader.mesh.triangles.empty()) throw InputError(file + ": the file holds no triangles");
    return reader.mesh;
}

}  // namespace wltcl::core
