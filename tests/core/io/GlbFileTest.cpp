// encodeGlb on a tetrahedron, read back by tinygltf (an independent reader): positions as
// float with the bounds glTF requires, the triangles' indices as given, normals only when
// given, sRGB colours turned linear, and the unit and up axis in the asset's extras.
#include "core/io/GlbFile.h"

#include <tiny_gltf.h>

#include <QtTest>

#include <cmath>
#include <cstring>

using namespace mensura;

namespace {
TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices.resize(4, 3);
  m.vertices << 0.0, 0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 2.25, 0.0, 0.1, 0.2, 3.0;
  m.faces.resize(4, 3);
  m.faces << 0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3;
  return m;
}

tinygltf::Model decode(const std::string& bytes) {
  tinygltf::TinyGLTF reader;
  tinygltf::Model model;
  std::string error, warning;
  if (!reader.LoadBinaryFromMemory(&model, &error, &warning,
                                   reinterpret_cast<const unsigned char*>(bytes.data()),
                                   unsigned(bytes.size())))
    throw std::runtime_error("tinygltf: " + error);
  return model;
}

// The accessor's elements as floats (or, for indices, unsigned ints), tightly packed.
template <class T>
std::vector<T> read(const tinygltf::Model& model, int accessorIndex, int components) {
  const tinygltf::Accessor& a = model.accessors.at(std::size_t(accessorIndex));
  const tinygltf::BufferView& view = model.bufferViews.at(std::size_t(a.bufferView));
  std::vector<T> out(a.count * std::size_t(components));
  std::memcpy(out.data(),
              model.buffers.at(std::size_t(view.buffer)).data.data() + view.byteOffset +
                  a.byteOffset,
              out.size() * sizeof(T));
  return out;
}
} // namespace

class GlbFileTest : public QObject {
  Q_OBJECT
private slots:
  void positionsAndTrianglesReadBack() {
    const TriangleMesh mesh = tetrahedron();
    const tinygltf::Model model = decode(encodeGlb(mesh));
    QCOMPARE(model.meshes.size(), std::size_t(1));
    QCOMPARE(model.scenes.size(), std::size_t(1));
    const tinygltf::Primitive& p = model.meshes[0].primitives.at(0);
    QCOMPARE(p.mode, TINYGLTF_MODE_TRIANGLES);
    QVERIFY(!p.attributes.count("NORMAL")); // none given
    QVERIFY(!p.attributes.count("COLOR_0"));
    const int position = p.attributes.at("POSITION");
    const std::vector<float> xyz = read<float>(model, position, 3);
    for (int v = 0; v < 4; ++v)
      for (int k = 0; k < 3; ++k)
        QCOMPARE(xyz[std::size_t(3 * v + k)], float(mesh.vertices(v, k)));
    const tinygltf::Accessor& a = model.accessors.at(std::size_t(position));
    const std::vector<double> lo{0.0, 0.0, 0.0}, hi{1.5, 2.25, 3.0};
    QCOMPARE(a.minValues, lo);
    QCOMPARE(a.maxValues, hi);
    QCOMPARE(model.accessors.at(std::size_t(p.indices)).componentType,
             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    const std::vector<std::uint32_t> indices = read<std::uint32_t>(model, p.indices, 1);
    QCOMPARE(indices.size(), std::size_t(12));
    for (int t = 0; t < 4; ++t)
      for (int k = 0; k < 3; ++k)
        QCOMPARE(int(indices[std::size_t(3 * t + k)]), mesh.faces(t, k));
    QVERIFY(model.asset.extras.Type() == tinygltf::NULL_TYPE); // no unit, no up given
  }

  void normalsColoursAndExtrasWhenGiven() {
    const TriangleMesh mesh = tetrahedron();
    Vertices normals(4, 3);
    normals << 0, 0, -1, 1, 0, 0, 0, 1, 0, 0.6, 0, 0.8;
    VertexColours colours(4, 3);
    colours << 0, 128, 255, 255, 255, 255, 0, 0, 0, 10, 20, 30;
    MeshWriteOptions options;
    options.normals = &normals;
    options.colours = &colours;
    options.unit = std::string(1, 'm'); // (not = "m": GCC 12 warns falsely, bug 105329)
    options.up = std::string("+") + 'y';
    const tinygltf::Model model = decode(encodeGlb(mesh, options));
    const tinygltf::Primitive& p = model.meshes[0].primitives.at(0);
    const std::vector<float> n = read<float>(model, p.attributes.at("NORMAL"), 3);
    for (int v = 0; v < 4; ++v)
      for (int k = 0; k < 3; ++k)
        QCOMPARE(n[std::size_t(3 * v + k)], float(normals(v, k)));
    const std::vector<float> rgb = read<float>(model, p.attributes.at("COLOR_0"), 3);
    // The sRGB transfer function undone: 128 -> ((128 / 255 + 0.055) / 1.055)^2.4.
    const double mid = std::pow((128.0 / 255.0 + 0.055) / 1.055, 2.4);
    QCOMPARE(rgb[0], 0.0f);
    QVERIFY(std::abs(rgb[1] - mid) < 1e-5);
    QCOMPARE(rgb[2], 1.0f);
    QVERIFY(std::abs(rgb[9] - 10.0 / 255.0 / 12.92) < 1e-6); // the linear toe below 0.04045
    QCOMPARE(model.asset.extras.Get("unit").Get<std::string>(), std::string("m"));
    QCOMPARE(model.asset.extras.Get("up").Get<std::string>(), std::string("+y"));
  }
};

QTEST_APPLESS_MAIN(GlbFileTest)
#include "GlbFileTest.moc"
