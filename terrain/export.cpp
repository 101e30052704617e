#include "terrain/export.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace regolith::terrain {
namespace {

/// The grid layout, in words, for the EXR header and terrain.yaml.
constexpr const char* kGridLayout =
    "pixel (col, row) is the grid point x = x0_m + col * spacing_m, y = y0_m - row * spacing_m "
    "(row 0 = north, columns west to east; world x east, y north, z up)";

void Append(const Mesh& part, const Eigen::Affine3f& T_world_part, Mesh* out) {
  const int base = static_cast<int>(out->vertices.size());
  for (const auto& v : part.vertices) out->vertices.push_back(T_world_part * v);
  for (const auto& t : part.triangles) out->triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

std::ofstream OpenForWriting(const std::string& path, std::ios::openmode mode = std::ios::out) {
  std::ofstream out(path, mode | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path);
  return out;
}

}  // namespace

Mesh WorldMesh(const Terrain& terrain) {
  Mesh mesh = HeightfieldMesh(terrain.height);
  size_t vertices = mesh.vertices.size(), triangles = mesh.triangles.size();
  for (const auto& rock : terrain.rocks) {
    vertices += terrain.rock_prototypes[rock.prototype].vertices.size();
    triangles += terrain.rock_prototypes[rock.prototype].triangles.size();
  }
  mesh.vertices.reserve(vertices + terrain.walls.vertices.size() + terrain.far_field.vertices.size());
  mesh.triangles.reserve(triangles + terrain.walls.triangles.size() + terrain.far_field.triangles.size());
  for (const auto& rock : terrain.rocks) Append(terrain.rock_prototypes[rock.prototype], rock.T_world_rock, &mesh);
  Append(terrain.walls, Eigen::Affine3f::Identity(), &mesh);
  Append(terrain.far_field, Eigen::Affine3f::Identity(), &mesh);
  return mesh;
}

void WritePly(const Mesh& mesh, const std::string& path) {
  std::ofstream out = OpenForWriting(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\ncomment regolith terrain, world frame [m]\n"
      << "element vertex " << mesh.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  static_assert(sizeof(Eigen::Vector3f) == 12 && sizeof(Eigen::Vector3i) == 12, "packed Eigen vectors");
  // x86-64 is little endian: the in-memory floats and ints are the file's bytes.
  out.write(reinterpret_cast<const char*>(mesh.vertices.data()),
            static_cast<std::streamsize>(mesh.vertices.size() * sizeof(Eigen::Vector3f)));
  // Faces in chunks of 1M (13 MB), so a 17M-triangle mesh does not need another 220 MB buffer.
  const size_t chunk = size_t{1} << 20;
  std::vector<char> faces;
  for (size_t first = 0; first < mesh.triangles.size(); first += chunk) {
    const size_t count = std::min(chunk, mesh.triangles.size() - first);
    faces.resize(count * 13);
    tbb::parallel_for(size_t{0}, count, [&](size_t i) {
      faces[i * 13] = 3;
      std::memcpy(&faces[i * 13 + 1], mesh.triangles[first + i].data(), 12);
    });
    out.write(faces.data(), static_cast<std::streamsize>(faces.size()));
  }
  if (!out) throw std::runtime_error("cannot write " + path + " (write failed)");
}

GridGeoref GeorefOf(const Heightfield& height) {
  return {height.origin_x_m, height.origin_y_m + (height.ny - 1) * height.resolution_m, height.resolution_m};
}

FloatImage HeightImage(const Heightfield& height) {
  FloatImage image{height.nx, height.ny, std::vector<float>(height.z.size()), GeorefOf(height)};
  for (int row = 0; row < height.ny; ++row)
    for (int col = 0; col < height.nx; ++col)
      image.pixels[static_cast<size_t>(row) * height.nx + col] = height.At(col, height.ny - 1 - row);
  return image;
}

FloatImage AlbedoImage(const Terrain& terrain) {
  const Heightfield& h = terrain.height;
  FloatImage image{h.nx, h.ny, std::vector<float>(h.z.size()), GeorefOf(h)};
  tbb::parallel_for(0, h.ny, [&](int row) {
    const int iy = h.ny - 1 - row;
    for (int ix = 0; ix < h.nx; ++ix) {
      const Eigen::Vector3f p(static_cast<float>(h.origin_x_m + ix * h.resolution_m),
                              static_cast<float>(h.origin_y_m + iy * h.resolution_m), h.At(ix, iy));
      image.pixels[static_cast<size_t>(row) * h.nx + ix] = terrain.albedo.At(p);
    }
  });
  return image;
}

void WriteExr(const FloatImage& image, const std::string& path, const std::string& channel) {
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.channels().insert(channel, Imf::Channel(Imf::FLOAT));
    if (image.georef.spacing_m > 0.0) {
      header.insert("regolith.x0_m", Imf::DoubleAttribute(image.georef.x0_m));
      header.insert("regolith.y0_m", Imf::DoubleAttribute(image.georef.y0_m));
      header.insert("regolith.spacing_m", Imf::DoubleAttribute(image.georef.spacing_m));
      header.insert("regolith.layout", Imf::StringAttribute(kGridLayout));
    }
    Imf::OutputFile file(path.c_str(), header);
    Imf::FrameBuffer frame;
    frame.insert(channel, Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(image.pixels.data())),
                                     sizeof(float), sizeof(float) * image.width));
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
}

FloatImage ReadExr(const std::string& path, const std::string& channel) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    if (!file.header().channels().findChannel(channel))
      throw std::runtime_error("no channel '" + channel + "'");
    FloatImage image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    image.pixels.resize(static_cast<size_t>(image.width) * image.height);
    char* base = reinterpret_cast<char*>(image.pixels.data()) -
                 (static_cast<ptrdiff_t>(window.min.x) + static_cast<ptrdiff_t>(window.min.y) * image.width) * sizeof(float);
    Imf::FrameBuffer frame;
    frame.insert(channel, Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * image.width));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    const auto* x0 = file.header().findTypedAttribute<Imf::DoubleAttribute>("regolith.x0_m");
    const auto* y0 = file.header().findTypedAttribute<Imf::DoubleAttribute>("regolith.y0_m");
    const auto* spacing = file.header().findTypedAttribute<Imf::DoubleAttribute>("regolith.spacing_m");
    if (x0 && y0 && spacing) image.georef = {x0->value(), y0->value(), spacing->value()};
    return image;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read " + path + ": " + e.what());
  }
}

void WriteTerrainYaml(const Terrain& terrain, const std::string& path) {
  std::ofstream out = OpenForWriting(path);
  const Heightfield& h = terrain.height;
  const GridGeoref g = GeorefOf(h);
  char text[1024];
  std::snprintf(text, sizeof(text),
                "# Layout of height.exr and albedo.exr (written by regolith terrain).\n"
                "# %s\n"
                "preset: %s\n"
                "seed: %llu\n"
                "size_m: %.17g\n"
                "width: %d           # columns, west to east (+x)\n"
                "height: %d          # rows, north to south (-y)\n"
                "spacing_m: %.17g    # grid spacing along x and y [m]\n"
                "x0_m: %.17g         # world x of column 0 [m]\n"
                "y0_m: %.17g         # world y of row 0 [m]\n"
                "height_exr: {channel: Y, unit: m, meaning: terrain height z (world frame, z up)}\n"
                "albedo_exr: {channel: Y, unit: '-', meaning: ground albedo at the grid point}\n",
                kGridLayout, PresetName(terrain.config.preset).c_str(),
                static_cast<unsigned long long>(terrain.config.seed), terrain.config.size_m, h.nx, h.ny,
                g.spacing_m, g.x0_m, g.y0_m);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path + " (write failed)");
}

void WriteRocksCsv(const std::vector<RockInstance>& rocks, const std::string& path) {
  std::ofstream out = OpenForWriting(path);
  out << "x,y,z,diameter\n";
  char line[128];
  for (const auto& r : rocks) {
    std::snprintf(line, sizeof(line), "%.5f,%.5f,%.5f,%.5f\n", r.center_world.x(), r.center_world.y(),
                  r.center_world.z(), r.diameter_m);
    out << line;
  }
  if (!out) throw std::runtime_error("cannot write " + path + " (write failed)");
}

}  // namespace regolith::terrain
