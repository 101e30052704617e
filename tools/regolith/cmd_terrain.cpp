// `regolith terrain`: generate a preset terrain and write mesh.ply, height.exr, albedo.exr, rocks.csv,
// terrain.yaml (the grids' georeference).
#include <chrono>
#include <filesystem>
#include <memory>
#include <iostream>
#include <stdexcept>
#include <string>

#include "terrain/export.h"
#include "terrain/terrain.h"
#include "tools/regolith/command.h"
#include "tools/regolith/render_io.h"

namespace {

using regolith::tools::Progress;
namespace terrain = regolith::terrain;

struct TerrainArgs {
  std::string preset = "etna";
  uint64_t seed = 42;
  double size_m = 40.0;
  double resolution_m = 0.02;
  bool resolution_given = false;  // otherwise the preset's default
  std::string out;
};

int Run(const TerrainArgs& args) {
  terrain::TerrainConfig config = terrain::MakePresetConfig(terrain::ParsePreset(args.preset), args.seed, args.size_m);
  if (args.resolution_given) config.resolution_m = args.resolution_m;
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument(why);
  const std::filesystem::path out(args.out);
  regolith::tools::PrepareWritableFolder(args.out);
  Progress progress("terrain " + args.preset, 5);
  const auto start = std::chrono::steady_clock::now();
  const terrain::Terrain t = terrain::Generate(config);
  progress.Update(1);
  const terrain::Mesh mesh = terrain::WorldMesh(t);
  terrain::WritePly(mesh, (out / "mesh.ply").string());
  progress.Update(2);
  terrain::WriteExr(terrain::HeightImage(t.height), (out / "height.exr").string());
  progress.Update(3);
  terrain::WriteExr(terrain::AlbedoImage(t), (out / "albedo.exr").string());
  progress.Update(4);
  terrain::WriteRocksCsv(t.rocks, (out / "rocks.csv").string());
  terrain::WriteTerrainYaml(t, (out / "terrain.yaml").string());
  progress.Update(5);
  progress.Finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "terrain " << args.preset << " seed " << args.seed << ": " << t.height.nx << "x" << t.height.ny
            << " grid at " << config.resolution_m << " m, " << t.craters.size() << " craters, " << t.rocks.size()
            << " rocks, " << mesh.triangles.size() << " triangles (" << seconds << " s)\n";
  for (const char* name : {"mesh.ply", "height.exr", "albedo.exr", "rocks.csv", "terrain.yaml"})
    std::cout << "  " << (out / name).string() << "\n";
  return 0;
}

const regolith::tools::CommandRegistrar kTerrain{
    "terrain", "Generate a procedural terrain and write mesh.ply, height.exr, albedo.exr, rocks.csv, terrain.yaml",
    [](CLI::App& sub) {
      auto args = std::make_shared<TerrainArgs>();
      sub.add_option("--preset", args->preset, "lab | etna | lunar | mars")->capture_default_str();
      sub.add_option("--seed", args->seed, "random seed")->capture_default_str()->check(regolith::tools::SeedValue());
      sub.add_option("--size", args->size_m, "side of the square terrain [m]")->capture_default_str();
      CLI::Option* resolution =
          sub.add_option("--resolution", args->resolution_m, "heightfield spacing [m] (default: the preset's)");
      sub.add_option("--out", args->out, "output folder")->required();
      return [args, resolution] {
        args->resolution_given = resolution->count() > 0;
        return Run(*args);
      };
    }};

}  // namespace
