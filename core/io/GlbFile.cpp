#include "core/io/GlbFile.h"

#include "core/common/InputError.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace mensura {
namespace {

constexpr int arrayBuffer = 34962;        // GL_ARRAY_BUFFER: vertex attributes
constexpr int elementArrayBuffer = 34963; // GL_ELEMENT_ARRAY_BUFFER: indices

// glTF's vertex colours are linear; ours are sRGB bytes.
float linearFromSrgb(std::uint8_t value) {
  const double c = value / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

// Appends `values` to the buffer as a new buffer view and returns the view's index.
int appendView(tinygltf::Model& model, const void* values, std::size_t bytes, int target) {
  std::vector<unsigned char>& data = model.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = bytes;
  view.target = target;
  data.resize(data.size() + bytes);
  std::memcpy(data.data() + view.byteOffset, values, bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

// A float VEC3 attribute, one row per vertex.
int appendVec3(tinygltf::Model& model, const std::vector<float>& rows, bool withBounds) {
  tinygltf::Accessor accessor;
  accessor.bufferView = appendView(model, rows.data(), rows.size() * sizeof(float), arrayBuffer);
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.type = TINYGLTF_TYPE_VEC3;
  accessor.count = rows.size() / 3;
  if (withBounds) {
    accessor.minValues.assign(3, std::numeric_limits<double>::infinity());
    accessor.maxValues.assign(3, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      accessor.minValues[i % 3] = std::min(accessor.minValues[i % 3], double(rows[i]));
      accessor.maxValues[i % 3] = std::max(accessor.maxValues[i % 3], double(rows[i]));
    }
  }
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

std::vector<float> floatRows(const Vertices& rows) {
  std::vector<float> out(static_cast<std::size_t>(rows.size()));
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      out[static_cast<std::size_t>(3 * i + k)] = static_cast<float>(rows(i, k));
  return out;
}

} // namespace

std::string encodeGlb(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Mensura " MENSURA_VERSION;
  tinygltf::Value::Object extras;
  if (!options.unit.empty()) extras["unit"] = tinygltf::Value(options.unit);
  if (!options.up.empty()) extras["up"] = tinygltf::Value(options.up);
  if (!extras.empty()) model.asset.extras = tinygltf::Value(std::move(extras));
  model.buffers.resize(1);

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = appendVec3(model, floatRows(mesh.vertices), true);
  if (options.normals) primitive.attributes["NORMAL"] = appendVec3(model, floatRows(*options.normals), false);
  if (options.colours) {
    std::vector<float> linear(static_cast<std::size_t>(options.colours->size()));
    for (Eigen::Index i = 0; i < options.colours->rows(); ++i)
      for (int k = 0; k < 3; ++k)
        linear[static_cast<std::size_t>(3 * i + k)] = linearFromSrgb((*options.colours)(i, k));
    primitive.attributes["COLOR_0"] = appendVec3(model, linear, false);
  }
  std::vector<std::uint32_t> indices(static_cast<std::size_t>(mesh.faces.size()));
  for (Eigen::Index t = 0; t < mesh.faces.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      indices[static_cast<std::size_t>(3 * t + k)] = static_cast<std::uint32_t>(mesh.faces(t, k));
  tinygltf::Accessor indexAccessor;
  indexAccessor.bufferView = appendView(model, indices.data(), indices.size() * sizeof(std::uint32_t),
                                        elementArrayBuffer);
  indexAccessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  indexAccessor.type = TINYGLTF_TYPE_SCALAR;
  indexAccessor.count = indices.size();
  model.accessors.push_back(indexAccessor);
  primitive.indices = static_cast<int>(model.accessors.size() - 1);

  // Vertex colours multiply the base colour: white then, a light neutral grey without them.
  tinygltf::Material material;
  material.name = "body";
  const double base = options.colours ? 1.0 : 0.8;
  material.pbrMetallicRoughness.baseColorFactor = {base, base, base, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(material);
  primitive.material = 0;

  tinygltf::Mesh body;
  body.name = "body";
  body.primitives.push_back(primitive);
  model.meshes.push_back(body);
  tinygltf::Node node;
  node.name = "body";
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out(std::ios::binary);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true) || !out)
    throw InputError("glb", "tinygltf could not encode the body");
  return std::move(out).str();
}

} // namespace mensura
